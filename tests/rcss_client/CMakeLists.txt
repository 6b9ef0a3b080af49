# Tests of rcss_protocol and rcss_client.
ka_add_test(rcss_protocol_test
  SOURCES protocol/sexpr_test.cpp protocol/params_test.cpp
  LIBS rcss_protocol)
