# The tooling above the layers, one library per concern, and the pitch command line over them.
#   pitch_match        tools/match        the match runner, match statistics, parameter overrides, bench
#   pitch_batch        tools/batch        batches of matches, result rows, statistics, progress, report
#   pitch_conform      tools/conform      replay of rcssserver traces and the comparison with them
#   pitch_render_jobs  tools/render_jobs  rendering logs and live matches to PNG frames, sheets, video
#   pitch_taxi         tools/taxi         the MAXQ-OP Taxi table
#   pitch_stats        tools/stats        match statistics from rcg logs, summaries, two-sample comparisons
#   pitch_races        tools/races        simulated passes raced against the planner's race model, its fit
#   pitch              tools/cli          the CLI11 commands (one file each) and main
function(pitch_tool_library name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()

pitch_tool_library(pitch_match match sim agents fmt::fmt)
pitch_tool_library(pitch_batch batch pitch_match render nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
pitch_tool_library(pitch_conform conform sim nlohmann_json::nlohmann_json)
pitch_tool_library(pitch_render_jobs render_jobs render sim Threads::Threads)
pitch_tool_library(pitch_taxi taxi planner nlohmann_json::nlohmann_json fmt::fmt)
pitch_tool_library(pitch_stats stats pitch_batch sim nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
pitch_tool_library(pitch_races races sim agents fmt::fmt)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(pitch_bin ${CLI_SOURCES})
set_target_properties(pitch_bin PROPERTIES OUTPUT_NAME pitch)
target_link_libraries(pitch_bin PRIVATE pitch_match pitch_batch pitch_conform pitch_render_jobs pitch_taxi
                      pitch_stats pitch_races CLI11::CLI11 fmt::fmt)

file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
if(BENCH_SOURCES)
  add_executable(pitch_benchmarks ${BENCH_SOURCES})
  target_link_libraries(pitch_benchmarks PRIVATE pitch_match render planner benchmark::benchmark)
endif()
