# The libFuzzer targets, built only in the fuzz tree (-DRENDU_FUZZ=ON with clang; scripts/test.sh) and run by
# tests/scripts/fuzz.sh: every file of regressions/, then a fixed number of executions each from a seed corpus.
# docs/reliability.md says what each covers and how to run a long campaign. In the other trees, test_fuzz_regressions
# runs the files of regressions/ through the same entry points (below).
if(NOT RENDU_FUZZ)
  # Each target's source once more, its entry point renamed, so that the Release and sanitizer trees replay what the
  # fuzzers found. Not the pipeline target: its two shaders would add the flattened back end's build time twice.
  set(replayed obj gltf ppm image scene_json replay cli_values)
  set(sources test_fuzz_regressions.cpp)
  foreach(name IN LISTS replayed)
    list(APPEND sources fuzz_${name}.cpp)
    set_source_files_properties(fuzz_${name}.cpp PROPERTIES COMPILE_DEFINITIONS
                                "LLVMFuzzerTestOneInput=fuzz_${name}_one_input;LLVMFuzzerInitialize=fuzz_${name}_initialize")
  endforeach()
  add_executable(test_fuzz_regressions ${sources})
  target_compile_definitions(test_fuzz_regressions PRIVATE RENDU_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions")
  target_link_libraries(test_fuzz_regressions PRIVATE app_cli viewer_models GTest::gtest_main rendu_warnings)
  gtest_discover_tests(test_fuzz_regressions)
  return()
endif()

add_library(fuzz_instrumented_libraries OBJECT instrumented_libraries.cpp)
target_compile_options(fuzz_instrumented_libraries PRIVATE -w)   # the libraries' code, not ours
target_link_libraries(fuzz_instrumented_libraries PRIVATE rendu::stb rendu::tinygltf nlohmann_json::nlohmann_json)

set(rendu_fuzzers obj gltf ppm image scene_json replay cli_values pipeline mesh_arrays)
foreach(name IN LISTS rendu_fuzzers)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE rendu_warnings)
  if(name STREQUAL "pipeline")
    target_link_libraries(fuzz_${name} PRIVATE raster)
  elseif(name STREQUAL "mesh_arrays")
    target_link_libraries(fuzz_${name} PRIVATE rendu_arrays)
    rendu_pipelines(fuzz_pipeline fuzz NAMESPACE fuzzing HEADERS tests/fuzz/fuzz_shaders.h TYPES CountShader ColorShader)
  else()
    target_link_libraries(fuzz_${name} PRIVATE app_cli fuzz_instrumented_libraries)
  endif()
endforeach()
target_link_libraries(fuzz_replay PRIVATE viewer_models)
list(TRANSFORM rendu_fuzzers PREPEND fuzz_)
add_custom_target(fuzzers DEPENDS ${rendu_fuzzers})
