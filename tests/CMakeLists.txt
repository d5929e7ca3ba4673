include(GoogleTest)
# One test executable per library, linking only that library (and the one it is tested
# through, where a suite needs real matches: named below); data under tests/data. Suites that
# run the pitch binary end to end depend on it being built.
function(pitch_test_suite suite)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*.cpp)
  add_executable(test_${suite} ${sources})
  target_link_libraries(test_${suite} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${suite} PRIVATE PITCH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                             PITCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(PITCH_TEST_PCH)
    target_precompile_headers(test_${suite} PRIVATE <gtest/gtest.h> <algorithm> <cmath> <filesystem> <fstream>
                              <map> <memory> <sstream> <string> <vector>)
  endif()
  gtest_discover_tests(test_${suite} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  add_dependencies(test_${suite} pitch_bin)
endfunction()

pitch_test_suite(sim sim nlohmann_json::nlohmann_json)
pitch_test_suite(planner planner)
pitch_test_suite(agents agents)
pitch_test_suite(render render Threads::Threads)
pitch_test_suite(match pitch_match)
pitch_test_suite(batch pitch_batch)
pitch_test_suite(conform pitch_conform)
pitch_test_suite(render_jobs pitch_render_jobs pitch_match)  # logs and live frames of real matches
pitch_test_suite(taxi pitch_taxi)
pitch_test_suite(stats pitch_stats)  # real logs of pitch matches and rcssserver's
pitch_test_suite(races pitch_races)

# The conformance replay of the recorded rcssserver traces, through the real command.
add_test(NAME conform_rcss COMMAND pitch_bin conform ${CMAKE_CURRENT_SOURCE_DIR}/data/rcss)

# The sanitized build's own checks (tools/pitch sanitize): LeakSanitizer with tools/lsan.supp
# passes Mesa's leak and still reports one of pitch's made beside it; UBSan does not recover.
if(PITCH_SANITIZE)
  add_executable(sanitizer_probe sanitize/sanitizer_probe.cpp)
  target_link_libraries(sanitizer_probe PRIVATE render)
  set(probe_env "ASAN_OPTIONS=detect_leaks=1:halt_on_error=1"
                "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tools/lsan.supp"
                "UBSAN_OPTIONS=halt_on_error=1")
  add_test(NAME sanitize_mesa_leak_suppressed COMMAND sanitizer_probe clean)
  add_test(NAME sanitize_pitch_leak_reported COMMAND sanitizer_probe leak)
  add_test(NAME sanitize_ub_is_fatal COMMAND sanitizer_probe overflow)
  set_tests_properties(sanitize_mesa_leak_suppressed sanitize_pitch_leak_reported sanitize_ub_is_fatal
                       PROPERTIES ENVIRONMENT "${probe_env}")
  set_tests_properties(sanitize_pitch_leak_reported PROPERTIES
                       PASS_REGULAR_EXPRESSION "Direct leak of 1234 byte\\(s\\) in 1 object\\(s\\)")
  set_tests_properties(sanitize_ub_is_fatal PROPERTIES
                       PASS_REGULAR_EXPRESSION "runtime error: signed integer overflow" FAIL_REGULAR_EXPRESSION "recovered")
endif()
