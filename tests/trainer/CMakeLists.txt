# Tests of trainer_core: operators, best list, schedule, checkpoints, .kwy reading, policy export, process evaluator.
ka_add_test(trainer_test
  SOURCES
    operators_test.cpp
    cross_entropy_test.cpp
    final_benchmark_test.cpp
    best_list_test.cpp
    three_phase_test.cpp
    ga_config_test.cpp
    kwy_log_test.cpp
    policy_export_test.cpp
    process_evaluator_test.cpp
    evaluator_settings_test.cpp
  LIBS trainer_core)
target_compile_definitions(trainer_test PRIVATE KA_TRAINER_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_subdirectory(inprocess)
add_subdirectory(registry)
