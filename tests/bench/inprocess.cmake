# bench_inprocess: in-process cycles per second (3v2, full agent code), in-process vs process evaluator episodes/s,
# KeepawayEnv steps per second.
if(TARGET keepaway_inprocess)
  add_executable(bench_inprocess ${CMAKE_CURRENT_LIST_DIR}/inprocess_bench.cpp)
  target_link_libraries(bench_inprocess PRIVATE keepaway_inprocess benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(bench_inprocess PRIVATE KA_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  if(TARGET minisim AND TARGET keepaway_player)
    add_dependencies(bench_inprocess minisim keepaway_player)
  endif()
endif()
