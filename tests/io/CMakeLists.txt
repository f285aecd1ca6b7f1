# Loader, mesh-operation and texture tests on the shared model corpus (../shared beside the clone; tests that need
# it skip when it is absent), plus the loaders rebuilt under AddressSanitizer and UBSan on the same corpus.
find_package(tinyobjloader CONFIG REQUIRED)   # libtinyobjloader-dev: a second opinion on the valid OBJ files
find_package(TinyGLTF REQUIRED)

set(RENDU_IO_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared")

add_executable(test_io
  test_gltf_loader.cpp
  test_mesh_ops.cpp
  test_obj_loader.cpp
  test_obj_vs_tinyobj.cpp
  test_texture.cpp
)
target_compile_definitions(test_io PRIVATE RENDU_SHARED_DIR="${RENDU_IO_SHARED_DIR}")
target_link_libraries(test_io PRIVATE app_io app_core tinyobjloader::tinyobjloader GTest::gtest_main rendu_warnings)
gtest_discover_tests(test_io DISCOVERY_TIMEOUT 60)

# The loader sources compiled again with sanitizers; only the loader tests, on bad/ and the real models. Objects
# here define every loader symbol, so the uninstrumented copies in app_io are never pulled from the archive.
add_executable(test_io_sanitized
  test_gltf_loader.cpp
  test_obj_loader.cpp
  ${PROJECT_SOURCE_DIR}/app/io/gltf_loader.cpp
  ${PROJECT_SOURCE_DIR}/app/io/load_options.cpp
  ${PROJECT_SOURCE_DIR}/app/io/obj_loader.cpp
  ${PROJECT_SOURCE_DIR}/app/mesh_ops.cpp
  ${PROJECT_SOURCE_DIR}/raster/texture.cpp
)
target_compile_definitions(test_io_sanitized PRIVATE RENDU_SHARED_DIR="${RENDU_IO_SHARED_DIR}")
target_compile_options(test_io_sanitized PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1)
target_link_options(test_io_sanitized PRIVATE -fsanitize=address,undefined)
target_link_libraries(test_io_sanitized PRIVATE app_core TinyGLTF::TinyGLTF GTest::gtest_main rendu_warnings)
add_test(NAME test_io_sanitized COMMAND test_io_sanitized)
set_tests_properties(test_io_sanitized PROPERTIES TIMEOUT 300
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
