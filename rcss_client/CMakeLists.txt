# rcss_protocol (codec and parameters, no sockets; in protocol/) and rcss_client (net, world model, skills, player cycle).
add_subdirectory(protocol)

add_library(rcss_client
  net/loopback_channel.cpp
  effector.cpp
  player_client.cpp
  net/udp_channel.cpp
  skills/command.cpp
  skills/kick.cpp
  skills/movement.cpp
  world/localisation.cpp
  world/physics.cpp
  world/world_model.cpp
)
target_link_libraries(rcss_client PUBLIC rcss_protocol Boost::system Threads::Threads spdlog::spdlog Eigen3::Eigen)
