# Tests of rcss_protocol.
ka_add_test(rcss_protocol_test
  SOURCES sexpr_test.cpp params_test.cpp
  LIBS rcss_protocol)
