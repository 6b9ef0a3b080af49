# rcss_protocol (codec and parameters, no sockets) and rcss_client (net, world model, skills, player cycle).
add_library(rcss_protocol
  protocol/decode_error.cpp
  protocol/params.cpp
  protocol/sexpr.cpp
)
target_link_libraries(rcss_protocol PUBLIC ka_options)

add_library(rcss_client
  client_placeholder.cpp
)
target_link_libraries(rcss_client PUBLIC rcss_protocol Boost::system Threads::Threads spdlog::spdlog Eigen3::Eigen)
