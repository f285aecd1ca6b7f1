cmake_minimum_required(VERSION 3.20)
project(rendu VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RENDU_VIEWER "Build the GLFW + ImGui viewer (needs a GL driver at run time, not at build time)" ON)
option(RENDU_TESTS "Build the test suite" ON)
option(RENDU_BENCH "Build the benchmarks (Google Benchmark)" ON)
option(RENDU_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RENDU_WERROR "Treat warnings as errors" OFF)

add_library(rendu_warnings INTERFACE)
# -Wno-psabi: the 8-lane vector types of raster/lanes.h pass through inline functions only, never across an ABI.
target_compile_options(rendu_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wdouble-promotion -Wno-psabi
                       $<$<BOOL:${RENDU_WERROR}>:-Werror>)
if(RENDU_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# Frame pointers keep the crash log's stack trace readable in Release builds.
add_compile_options(-fno-omit-frame-pointer)
# Nothing reads errno after a maths call: without it sqrt is one instruction, not an instruction and a libm fallback.
add_compile_options(-fno-math-errno)
# Contracting a * b + c into one FMA changes its rounding: the SIMD lanes and the scalar path must compute the same bits.
add_compile_options(-ffp-contract=off)

include(third_party/dependencies.cmake)   # imported targets must be visible to every folder
add_subdirectory(raster)
add_subdirectory(shaders_cpu)
add_subdirectory(app)
if(RENDU_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RENDU_BENCH)
  add_subdirectory(bench)
endif()
