# Test suites, one executable per module, discovered by ctest; benchmarks and fuzzers behind their options.
include(GoogleTest)
set(KA_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Adds a GoogleTest executable NAME from SOURCES linked to LIBS, with KA_TEST_DATA_DIR and KA_BIN_DIR defined.
function(ka_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE KA_TEST_DATA_DIR="${KA_TEST_DATA_DIR}" KA_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(rcss_client)
