# bench_keepaway: one keepaway agent cycle (decode, world update, features, decision, encode) and its parts.
add_executable(bench_keepaway ${CMAKE_CURRENT_LIST_DIR}/keepaway_bench.cpp)
target_link_libraries(bench_keepaway PRIVATE keepaway benchmark::benchmark benchmark::benchmark_main)
get_filename_component(ka_bench_keepaway_data ${CMAKE_CURRENT_LIST_DIR}/../data ABSOLUTE)
target_compile_definitions(bench_keepaway PRIVATE KA_TEST_DATA_DIR="${ka_bench_keepaway_data}")
