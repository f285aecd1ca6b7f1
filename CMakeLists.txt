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
option(RENDU_PYTHON "Build the Python module (pybind11-dev, python3-dev, python3-numpy)" ON)
option(RENDU_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RENDU_SANITIZE_THREAD "Build with ThreadSanitizer; the pipeline's threads are then std::threads (raster/parallel.cpp)" OFF)
option(RENDU_WERROR "Treat warnings as errors" OFF)
option(RENDU_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; build the target 'fuzzers')" OFF)

# A compiler cache for developers' rebuilds, where one is installed; docs/build.md's figures are without it
# (-DRENDU_CCACHE=OFF), and nothing installs it.
option(RENDU_CCACHE "Compile through ccache when it is installed" ON)
if(RENDU_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(RENDU_CCACHE_PROGRAM ccache)
  if(RENDU_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${RENDU_CCACHE_PROGRAM}")
    message(STATUS "Compiling through ${RENDU_CCACHE_PROGRAM} (-DRENDU_CCACHE=OFF to time the build)")
  endif()
endif()

add_library(rendu_warnings INTERFACE)
# -Wno-psabi: the 8-lane vector types of raster/lanes.h pass through inline functions only, never across an ABI.
target_compile_options(rendu_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wdouble-promotion -Wno-psabi
                       $<$<BOOL:${RENDU_WERROR}>:-Werror>
                       # clang's -Wdouble-promotion also flags the float-to-double initialisations the clipper makes on
                       # purpose (for range, not precision); GCC's, the one CI holds to -Werror, does not.
                       $<$<CXX_COMPILER_ID:Clang>:-Wno-double-promotion>)
if(RENDU_SANITIZE AND RENDU_SANITIZE_THREAD)
  message(FATAL_ERROR "RENDU_SANITIZE and RENDU_SANITIZE_THREAD need two build trees: the sanitizers do not combine")
endif()
if(RENDU_SANITIZE)
  # float-cast-overflow is not in GCC's "undefined" (it is in clang's, which the fuzz tree uses): a float beyond an
  # integer's range cast to it is undefined behaviour all the same.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
if(RENDU_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()
if(RENDU_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RENDU_FUZZ needs clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++ ...")
  endif()
  # Coverage for the fuzzer in every object, ASan and UBSan on them; -fsanitize=fuzzer (libFuzzer's main) is added
  # to the fuzz targets alone.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RENDU_SANITIZE OR RENDU_SANITIZE_THREAD OR RENDU_FUZZ)
  add_compile_definitions(RENDU_NO_FLATTEN)   # raster/isa.h: the same code, built in a fraction of the time
  set(rendu_avx2_default OFF)                 # the robustness trees build the one ISA they check
else()
  set(rendu_avx2_default ON)
endif()
option(RENDU_AVX2 "Compile the hot path a second time for AVX2, chosen at run time (raster/isa.h)" ${rendu_avx2_default})
if(NOT RENDU_AVX2)
  add_compile_definitions(RENDU_NO_AVX2)
endif()
# Frame pointers keep the crash log's stack trace readable in Release builds, and line tables (-g1: no types, no
# variables; the code generated is the same) let it name each frame's file and line. The package is stripped.
add_compile_options(-fno-omit-frame-pointer -g1)
# Nothing reads errno after a maths call: without it sqrt is one instruction, not an instruction and a libm fallback.
add_compile_options(-fno-math-errno)
# Contracting a * b + c into one FMA changes its rounding: the SIMD lanes and the scalar path must compute the same bits.
add_compile_options(-ffp-contract=off)

# librendu (app/api) is a shared library holding the app's static ones: they are position-independent, and calls between
# their functions stay direct (no interposition through the PLT), as in the executable.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

include(GNUInstallDirs)
# Three packages from one install: rendu (the program, its data and librendu.so.0), rendu-dev (the header, the
# CMake package and the librendu.so link) and python3-rendu (the module). An install() that names no component is
# the program's.
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME rendu)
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
if(RENDU_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Install and package: `cmake --install build [--prefix P]` puts bin/rendu, its man page, docs and example scenes under
# P; `cpack -G DEB` in the build folder makes rendu_<version>_<arch>.deb (tests/scripts/package.sh checks both).
install(TARGETS rendu RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md" PATTERN "*.py" PATTERN "*.png")
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rendu/assets)
find_program(HELP2MAN help2man)
if(HELP2MAN)
  # The man page is rendu --help, as help2man lays it out.
  add_custom_command(OUTPUT rendu.1.gz
                     COMMAND ${HELP2MAN} --no-info --no-discard-stderr --name "a CPU projective renderer" --output rendu.1 $<TARGET_FILE:rendu>
                     COMMAND gzip -n -9 -f rendu.1
                     DEPENDS rendu VERBATIM)
  add_custom_target(rendu_man ALL DEPENDS rendu.1.gz)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rendu.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (scripts/install-deps.sh installs it)")
endif()

set(CPACK_PACKAGE_NAME rendu)
set(CPACK_PACKAGE_VENDOR "rendu")
set(CPACK_PACKAGE_CONTACT "rendu developers <rendu@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "CPU projective renderer: the OpenGL pipeline in plain C++, with a teaching viewer")
set(CPACK_PACKAGE_DESCRIPTION "rendu runs the OpenGL pipeline on the CPU: lines, triangles, depth, projection, Phong
 lighting and textures, with the same pixel coverage as OpenGL. A GLFW and Dear ImGui viewer shows each algorithm
 step by step; a headless mode writes frames, frame ranges of an orbit, or a PPM stream.")
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)  # rendu-dev Depends on rendu, of the same version
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends from dpkg-shlibdeps (dpkg-dev), for each package
set(CPACK_DEBIAN_RENDU_PACKAGE_NAME rendu)
# The OpenGL driver the viewer needs is loaded at run time, so dpkg-shlibdeps cannot see it; nor PLplot's cairo
# driver, which `rendu report` loads to draw error_vs_time.png (the rest of Depends comes from dpkg-shlibdeps).
set(CPACK_DEBIAN_RENDU_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
set(CPACK_DEBIAN_RENDU_PACKAGE_DEPENDS "plplot-driver-cairo")
set(CPACK_COMPONENT_RENDU_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME rendu-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_DEV_DEPENDS rendu)
set(CPACK_COMPONENT_DEV_DESCRIPTION "CPU projective renderer: the C++ library's header and CMake package
 include/rendu/rendu.h and find_package(rendu CONFIG REQUIRED), linking rendu::rendu (librendu.so).")
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-rendu)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
# The module is built for one interpreter's ABI (its file name says which), and its arrays are numpy's.
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "${RENDU_PYTHON_DEPENDS}")
set(CPACK_COMPONENT_PYTHON_DESCRIPTION "CPU projective renderer: the Python module
 rendu.load, rendu.Mesh and rendu.render, which returns the colour and the exact buffers as numpy arrays.")
set(CPACK_COMPONENTS_ALL rendu)
if(TARGET rendu_library)
  list(APPEND CPACK_COMPONENTS_ALL dev)
endif()
if(TARGET rendu_python)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
include(CPack)
