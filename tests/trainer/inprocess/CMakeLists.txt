# Tests of keepaway_inprocess: match determinism and .kwy records, the evaluator, the KeepawayEnv checker, Sarsa learning.
ka_add_test(inprocess_test
  SOURCES
    in_process_match_test.cpp
    in_process_evaluator_test.cpp
    keepaway_env_test.cpp
    sarsa_learning_test.cpp
    typed_messages_golden_test.cpp
    determinism_hash_test.cpp
  LIBS keepaway_inprocess)
target_compile_definitions(inprocess_test PRIVATE KA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
