# tests/viewer: the viewer's step models and input pieces (no GL, always built), and the viewer end to end under Xvfb.
add_executable(test_viewer_models
  test_steps.cpp
  test_viewer_files.cpp
  test_viewer_input.cpp
)
target_compile_definitions(test_viewer_models PRIVATE RENDU_ASSET_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
target_link_libraries(test_viewer_models PRIVATE viewer_models GTest::gtest_main rendu_warnings)
gtest_discover_tests(test_viewer_models DISCOVERY_TIMEOUT 30)

add_executable(check_screenshot check_screenshot.cpp)
target_link_libraries(check_screenshot PRIVATE app_report rendu_warnings)

set(VIEWER_SMOKE "${CMAKE_CURRENT_SOURCE_DIR}/viewer_smoke.sh")
add_test(NAME viewer_headless_without_display
         COMMAND bash ${VIEWER_SMOKE} headless $<TARGET_FILE:rendu> $<TARGET_FILE:check_screenshot>)
set_tests_properties(viewer_headless_without_display PROPERTIES TIMEOUT 60)
if(TARGET app_viewer)
  add_test(NAME viewer_xvfb_screenshot
           COMMAND bash ${VIEWER_SMOKE} screenshot $<TARGET_FILE:rendu> $<TARGET_FILE:check_screenshot>)
  add_test(NAME viewer_xvfb_xdotool_drag
           COMMAND bash ${VIEWER_SMOKE} xdotool $<TARGET_FILE:rendu> $<TARGET_FILE:check_screenshot>)
  # Each starts its own X servers; xvfb-run -a can race for a display number, so they take turns. Skipped (77) when
  # a tool is missing.
  set_tests_properties(viewer_xvfb_screenshot viewer_xvfb_xdotool_drag PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77 RESOURCE_LOCK xvfb)
endif()
