cmake_minimum_required(VERSION 3.20)
project(pitch VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(PITCH_WERROR "Treat compiler warnings as errors (-Werror)" OFF)

# Determinism: strict IEEE arithmetic, no contraction of a*b+c into FMA.
add_compile_options(-Wall -Wextra -Wshadow -ffp-contract=off)
if(PITCH_WERROR)
  add_compile_options(-Werror)
endif()

# Sanitized build (CI runs the whole suite in it): AddressSanitizer with LeakSanitizer, and
# UndefinedBehaviorSanitizer; the first report of either ends the process with an error.
option(PITCH_SANITIZE "Build everything with -fsanitize=address,undefined -fno-sanitize-recover=all" OFF)
# libFuzzer targets of the parsers of outside text (tests/fuzz); clang only.
option(PITCH_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
if(PITCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(PITCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PITCH_FUZZ=ON needs clang (libFuzzer); this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
endif()
# Precompiled gtest and standard headers for the test suites: the sanitized clang build turns
# it on to save build time in CI (the gcc build compiles every header itself).
option(PITCH_TEST_PCH "Precompile gtest and standard headers for the test suites" OFF)

find_package(PkgConfig REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(ZLIB REQUIRED)

enable_testing()

add_subdirectory(sim)
add_subdirectory(planner)
add_subdirectory(agents)
add_subdirectory(render)
add_subdirectory(tools)
add_subdirectory(tests)
if(PITCH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
