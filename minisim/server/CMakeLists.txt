# minisim_server: handshake, sessions, per-version encoding, clocks, UDP front end; and the minisim executable.
add_library(minisim_server
  command_parser.cpp
  decoded_sensations.cpp
  encoders.cpp
  game_log_writer.cpp
  show_text.cpp
  monitor_commands.cpp
  server.cpp
  synch_schedule.cpp
  server_config.cpp
  udp_front_end.cpp
  param_messages.cpp
)
target_link_libraries(minisim_server PUBLIC minisim_core rcss_protocol spdlog::spdlog Boost::system Threads::Threads)
