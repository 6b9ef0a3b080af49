# bench_client: one world-model update from a 360-degree keepaway see (decode + apply), a whole cycle, and skill calls.
add_executable(bench_client ${CMAKE_CURRENT_LIST_DIR}/client_bench.cpp)
target_link_libraries(bench_client PRIVATE rcss_client benchmark::benchmark benchmark::benchmark_main)
get_filename_component(ka_bench_client_data ${CMAKE_CURRENT_LIST_DIR}/../data ABSOLUTE)
target_compile_definitions(bench_client PRIVATE KA_TEST_DATA_DIR="${ka_bench_client_data}")
