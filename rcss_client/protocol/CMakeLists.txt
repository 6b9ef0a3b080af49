# rcss_protocol: s-expression codec, typed messages and commands, parameters. No sockets.
add_library(rcss_protocol
  decode_error.cpp
  params.cpp
  sexpr.cpp
)
target_link_libraries(rcss_protocol PUBLIC ka_options)
