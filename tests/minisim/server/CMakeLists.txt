# Tests of minisim_server: command parser, parameter messages, encoders, sessions, clocks, configuration.
ka_add_test(minisim_server_test
  SOURCES
    command_parser_test.cpp
    param_messages_test.cpp
    server_test.cpp
    server_config_test.cpp
    encoders_test.cpp
  LIBS minisim_server)
