# libFuzzer targets (PITCH_FUZZ=ON, clang): one per parser of outside text, fuzz_NAME from
# NAME.cpp, each with its seed corpus in corpus/NAME. `tools/pitch fuzz` builds and runs them.
# Coverage feedback from the libraries that hold the parsers (PRIVATE: the test suites that
# link them are not instrumented themselves); the targets link libFuzzer's main.
foreach(lib sim pitch_match pitch_batch pitch_conform pitch_render_jobs)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
file(GLOB targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${targets})
  get_filename_component(name ${source} NAME_WE)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE pitch_conform pitch_batch pitch_match pitch_render_jobs sim)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
