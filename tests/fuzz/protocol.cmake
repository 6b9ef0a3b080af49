# fuzz_decoder: libFuzzer over rcss_protocol's MessageDecoder (seed corpus: the transcripts, see scripts/fuzz.sh).
add_executable(fuzz_decoder ${CMAKE_CURRENT_LIST_DIR}/fuzz_decoder.cpp)
target_link_libraries(fuzz_decoder PRIVATE rcss_protocol)
target_link_options(fuzz_decoder PRIVATE -fsanitize=fuzzer,address,undefined)
