# Test suites, one executable per module, discovered by ctest; benchmarks and fuzzers behind their options.
include(GoogleTest)
set(KA_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Adds a GoogleTest executable NAME from SOURCES linked to LIBS, with KA_TEST_DATA_DIR and KA_BIN_DIR defined.
function(ka_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE KA_TEST_DATA_DIR="${KA_TEST_DATA_DIR}" KA_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(rcss_client)
add_subdirectory(minisim)
add_subdirectory(keepaway_agent)
add_subdirectory(trainer)
add_subdirectory(render)
add_subdirectory(integration)
# The report of scripts/compare_servers.sh on synthetic episode logs (no server); needs Debian's python3-scipy etc. (setup.sh).
add_test(NAME compare_servers_report_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_compare_servers_report.py)
set_tests_properties(compare_servers_report_test PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
# scripts/benchmark_policies.sh on minisim: policy files of one name in two folders keep their own episodes.
add_test(NAME benchmark_policies_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_benchmark_policies.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(benchmark_policies_test PROPERTIES TIMEOUT 300)
# scripts/compare_runs on synthetic run directories; needs Debian's python3-numpy and python3-matplotlib.
if(TARGET _keepaway)
  add_test(NAME python_keepaway_test
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_keepaway_test PROPERTIES TIMEOUT 300
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;KA_BIN_DIR=${CMAKE_BINARY_DIR}/bin")
endif()
add_test(NAME compare_runs_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_compare_runs.py)
set_tests_properties(compare_runs_test PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
# The tree's C++ is formatted as .clang-format says (Debian's clang-format).
add_test(NAME clang_format_test COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(clang_format_test PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
# The production code passes .clang-tidy's checks (Debian's clang-tidy; on in CI: scripts/test.sh with CI=true).
if(KA_CLANG_TIDY_TEST)
  add_test(NAME clang_tidy_test COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_tidy.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(clang_tidy_test PROPERTIES TIMEOUT 3000 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
# scripts/learning_curve on synthetic learning runs; needs Debian's python3-numpy and python3-matplotlib.
add_test(NAME learning_curve_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_learning_curve.py)
set_tests_properties(learning_curve_test PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
if(KA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(KA_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
