# Tests of rcss_protocol.
ka_add_test(rcss_protocol_test
  SOURCES sexpr_test.cpp params_test.cpp landmarks_test.cpp transcripts_test.cpp
    decoder_test.cpp malformed_test.cpp commands_test.cpp numbers_test.cpp
    alloc_test.cpp landmarks_truth_test.cpp format_g_test.cpp game_log_reader_test.cpp splitmix64_test.cpp
  LIBS rcss_protocol)
