# Tests of keepaway_inprocess: match determinism and .kwy records, the evaluator, the KeepawayEnv checker, Sarsa learning.
ka_add_test(inprocess_test
  SOURCES
    in_process_match_test.cpp
    in_process_evaluator_test.cpp
    keepaway_env_test.cpp
    sarsa_learning_test.cpp
  LIBS keepaway_inprocess)
