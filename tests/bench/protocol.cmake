# bench_protocol: decode throughput of a 360-degree keepaway see and a sense_body (messages/s, MB/s), command writing.
add_executable(bench_protocol ${CMAKE_CURRENT_LIST_DIR}/protocol_bench.cpp)
target_link_libraries(bench_protocol PRIVATE rcss_protocol benchmark::benchmark benchmark::benchmark_main)
get_filename_component(ka_bench_protocol_data ${CMAKE_CURRENT_LIST_DIR}/../data ABSOLUTE)
target_compile_definitions(bench_protocol PRIVATE KA_TEST_DATA_DIR="${ka_bench_protocol_data}")
