# test_textures: textures through the whole pipeline (texel colours, perspective-correct uv, mip selection, wrap
# modes, sRGB), the --texture / --filter options through the rendu binary, the handout's dino, plane and monkey
# (assets/scenes/handout_*.json with ../shared/seed_data as their data folder; skipped without it) and the glTF texture models, against goldens in golden/.
add_executable(test_textures test_textures.cpp)
target_link_libraries(test_textures PRIVATE app_render app_io GTest::gtest_main rendu_warnings)
target_compile_definitions(test_textures PRIVATE
  RENDU_BIN="$<TARGET_FILE:rendu>"
  RENDU_ASSET_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
  RENDU_TEXTURE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  RENDU_SHARED_DIR="${RENDU_SHARED_DIR}"
  RENDU_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/textures_actual")
add_dependencies(test_textures rendu)
gtest_discover_tests(test_textures DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
