# bench_minisim_server: synchronous cycles/s over UDP with five trivial clients (the bench client is synch_clients.*).
add_executable(bench_minisim_server
  ${CMAKE_CURRENT_LIST_DIR}/minisim_server/bench_minisim_server.cpp
  ${CMAKE_CURRENT_LIST_DIR}/minisim_server/synch_clients.cpp)
target_link_libraries(bench_minisim_server PRIVATE minisim_server benchmark::benchmark benchmark::benchmark_main)

# minisim_bench_client: the same five clients as a program, to measure any server (minisim or rcssserver) from outside.
add_executable(minisim_bench_client
  ${CMAKE_CURRENT_LIST_DIR}/minisim_server/synch_client_main.cpp
  ${CMAKE_CURRENT_LIST_DIR}/minisim_server/synch_clients.cpp)
target_link_libraries(minisim_bench_client PRIVATE ka_options)
