# Library of command implementations (shared with the tests), and the pitch executable.
file(GLOB_RECURSE TOOLS_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cpp)
add_library(pitch_tools STATIC ${TOOLS_LIB_SOURCES})
target_include_directories(pitch_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pitch_tools PUBLIC sim agents planner render nlohmann_json::nlohmann_json fmt::fmt
                      Threads::Threads)
# The command implementations parse their own options.
target_link_libraries(pitch_tools PRIVATE CLI11::CLI11)

add_executable(pitch_bin ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
set_target_properties(pitch_bin PROPERTIES OUTPUT_NAME pitch)
target_link_libraries(pitch_bin PRIVATE pitch_tools CLI11::CLI11)

file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
if(BENCH_SOURCES)
  add_executable(pitch_benchmarks ${BENCH_SOURCES})
  target_link_libraries(pitch_benchmarks PRIVATE pitch_tools benchmark::benchmark)
endif()
