# Loader, mesh-operation and texture tests on the shared model corpus (../shared beside the clone; tests that need
# it skip when it is absent). The sanitizer tree of scripts/test.sh runs them under AddressSanitizer and UBSan.
find_package(tinyobjloader CONFIG REQUIRED)   # libtinyobjloader-dev: a second opinion on the valid OBJ files

set(RENDU_IO_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared")

add_executable(test_io
  test_gltf_loader.cpp
  test_mesh_ops.cpp
  test_obj_loader.cpp
  test_obj_vs_tinyobj.cpp
  test_texture.cpp
)
target_compile_definitions(test_io PRIVATE RENDU_SHARED_DIR="${RENDU_IO_SHARED_DIR}")
target_link_libraries(test_io PRIVATE app_io tinyobjloader::tinyobjloader GTest::gtest_main rendu_warnings)
gtest_discover_tests(test_io DISCOVERY_TIMEOUT 60)
