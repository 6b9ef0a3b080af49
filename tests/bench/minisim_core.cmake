# bench_minisim_core: in-process Simulation::step cycles per second with 3 keepers, 2 takers and their sensors.
add_executable(bench_minisim_core ${CMAKE_CURRENT_LIST_DIR}/bench_minisim_core.cpp)
target_link_libraries(bench_minisim_core PRIVATE minisim_core benchmark::benchmark benchmark::benchmark_main)
