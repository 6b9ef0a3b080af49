# bench_trainer: the process evaluator's evaluations/s and episodes/s at N_D = 10 (minisim + keepaway_player
# processes) and the projected wall time of a run with the thesis defaults; GA operator costs.
add_executable(bench_trainer ${CMAKE_CURRENT_LIST_DIR}/trainer_bench.cpp)
target_link_libraries(bench_trainer PRIVATE trainer_core benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bench_trainer PRIVATE KA_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
if(TARGET minisim AND TARGET keepaway_player)
  add_dependencies(bench_trainer minisim keepaway_player)
endif()
