include(GoogleTest)
# One test executable per library folder; data under tests/data.
foreach(suite sim agents planner render tools)
  file(GLOB_RECURSE SUITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*.cpp)
  if(SUITE_SOURCES)
    add_executable(test_${suite} ${SUITE_SOURCES})
    target_link_libraries(test_${suite} PRIVATE pitch_tools Threads::Threads GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${suite} PRIVATE PITCH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                               PITCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(test_${suite} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
    # End-to-end tests run the pitch binary itself.
    add_dependencies(test_${suite} pitch_bin)
  endif()
endforeach()

# The conformance replay of the recorded rcssserver traces, through the real command.
add_test(NAME conform_rcss COMMAND pitch_bin conform ${CMAKE_CURRENT_SOURCE_DIR}/data/rcss)
