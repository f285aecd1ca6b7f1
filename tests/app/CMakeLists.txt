# test_app: scene JSON, image files, the asset scenes against their golden images and properties, --trace, and the
# handout index (docs/handout.md).
add_executable(test_app
  test_scene_json.cpp
  test_image_io.cpp
  test_asset_scenes.cpp
  test_model_cameras_lights.cpp
  test_gltf_export.cpp
  test_two_sided.cpp
  test_trace.cpp
  test_handout_index.cpp
  test_frame_writer.cpp
  test_progress.cpp
  test_antialiasing_depth.cpp
  test_calibrated_camera.cpp
  test_aov.cpp
)
target_link_libraries(test_app PRIVATE app_headless app_report viewer_models rendu::stb GTest::gtest_main rendu_warnings)
target_compile_definitions(test_app PRIVATE
  RENDU_ASSET_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
  RENDU_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  RENDU_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  RENDU_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  RENDU_SHARED_DIR="${RENDU_SHARED_DIR}"
  RENDU_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden_actual")
gtest_discover_tests(test_app DISCOVERY_TIMEOUT 30)
