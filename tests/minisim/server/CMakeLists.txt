# Tests of minisim_server: command parser, parameter messages, encoders, sessions, clocks, configuration, monitors.
ka_add_test(minisim_server_test
  SOURCES
    command_parser_test.cpp
    param_messages_test.cpp
    server_test.cpp
    server_config_test.cpp
    encoders_test.cpp
    game_log_writer_test.cpp
    monitor_test.cpp
  LIBS minisim_server)

# minisim's synchronous cycle against rcssserver 15.0.1 recordings of our agents (tests/data/rcssserver15/our_agents).
ka_add_test(minisim_synch_replay_test
  SOURCES synch_replay_test.cpp
  LIBS minisim_server)
