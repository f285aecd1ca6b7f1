# test_scenes3d: the handout's §6 asset scenes (projected triangle, lit triangle, figure 5's sphere) with both
# rasterizers against their goldens in tests/golden3d/, their lighting properties, and every view mode.
add_executable(test_scenes3d test_scenes3d.cpp)
target_link_libraries(test_scenes3d PRIVATE app_cli app_render GTest::gtest_main rendu_warnings)
target_compile_definitions(test_scenes3d PRIVATE
  RENDU_ASSET_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
  RENDU_GOLDEN3D_DIR="${PROJECT_SOURCE_DIR}/tests/golden3d"
  RENDU_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden3d_actual")
gtest_discover_tests(test_scenes3d DISCOVERY_TIMEOUT 30)
