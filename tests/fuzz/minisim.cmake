# fuzz_minisim_commands: libFuzzer over minisim's command parser and the Server acting on it (scripts/fuzz.sh runs it).
add_executable(fuzz_minisim_commands ${CMAKE_CURRENT_LIST_DIR}/fuzz_minisim_commands.cpp)
target_link_libraries(fuzz_minisim_commands PRIVATE minisim_server)
target_link_options(fuzz_minisim_commands PRIVATE -fsanitize=fuzzer,address,undefined)
