# rendu's test suite: one GoogleTest executable per folder (one .cpp per topic), the golden images of the asset
# scenes, and the command-line end-to-end scripts. Everything runs through ctest.
include(GoogleTest)

# The handout's seed data lives beside the clone (../shared, the same layout in CI). Only the tests that compare
# with its reference images read it; they skip, saying why, when it is missing, and nothing else needs it.
set(RENDU_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared")
if(NOT EXISTS "${RENDU_SHARED_DIR}/seed_data")
  message(STATUS "tests: ${RENDU_SHARED_DIR}/seed_data not found; tests that compare with the handout's images will skip")
  set(RENDU_SHARED_DIR "")
endif()

add_subdirectory(raster)
add_subdirectory(app)

add_test(NAME cli_end_to_end
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/cli_end_to_end.sh" "$<TARGET_FILE:rendu>")
set_tests_properties(cli_end_to_end PROPERTIES TIMEOUT 60)
add_test(NAME frame_range_and_stream
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/frame_range_and_stream.sh" "$<TARGET_FILE:rendu>")
set_tests_properties(frame_range_and_stream PROPERTIES TIMEOUT 120)
add_test(NAME compare_end_to_end
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/compare_end_to_end.sh" "$<TARGET_FILE:rendu>")
set_tests_properties(compare_end_to_end PROPERTIES TIMEOUT 60)
if(NOT RENDU_SANITIZE AND NOT RENDU_SANITIZE_THREAD)   # the package is the Release tree's, with the viewer
  add_test(NAME package
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/package.sh" "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(package PROPERTIES TIMEOUT 300)
  # The library's package, built against by a program outside the tree (the sanitizer trees' would need their runtimes).
  add_test(NAME cmake_package
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/cmake_package.sh" "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}" "$<TARGET_FILE:rendu>")
  set_tests_properties(cmake_package PROPERTIES TIMEOUT 300)
endif()
if(TARGET rendu_python)   # the module and its examples, with the interpreter it was built for (python3-pytest)
  add_test(NAME python COMMAND "${RENDU_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/python")
  set_tests_properties(python PROPERTIES TIMEOUT 180 ENVIRONMENT
                       "PYTHONPATH=$<TARGET_FILE_DIR:rendu_python>;RENDU_BINARY=$<TARGET_FILE:rendu>;RENDU_SHARED_DIR=${RENDU_SHARED_DIR}")
endif()
add_test(NAME isa_agreement
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/isa_agreement.sh" "$<TARGET_FILE:rendu>" "${PROJECT_SOURCE_DIR}/assets/scenes"
                 $<$<NOT:$<BOOL:${RENDU_AVX2}>>:--one-isa>)
set_tests_properties(isa_agreement PROPERTIES TIMEOUT 120)
add_test(NAME limits
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/limits.sh" "$<TARGET_FILE:rendu>" $<$<BOOL:${RENDU_SANITIZE}>:--no-soak>)
set_tests_properties(limits PROPERTIES TIMEOUT 180)
add_test(NAME report_end_to_end
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/report.sh" "$<TARGET_FILE:rendu>")
set_tests_properties(report_end_to_end PROPERTIES TIMEOUT 120)
add_test(NAME full_disk
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/full_disk.sh" "$<TARGET_FILE:rendu>")
set_tests_properties(full_disk PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
# app/'s folders, their CMake targets and their includes against the layer table of docs/architecture.md.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layers COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layers.py" "${PROJECT_SOURCE_DIR}")
add_subdirectory(glref)
add_subdirectory(pipeline)
add_subdirectory(io)
add_subdirectory(viewer)
add_subdirectory(scenes3d)
add_subdirectory(textures)
add_subdirectory(report)
add_subdirectory(fuzz)
