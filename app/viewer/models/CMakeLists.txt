# viewer_models: what the viewer shows, without GL, so that tests drive it headless.
add_library(viewer_models STATIC
  bresenham_steps.cpp
  camera_control.cpp
  file_browser.cpp
  frame_diff.cpp
  handout_scenes.cpp
  mouse_camera.cpp
  replay_player.cpp
  replay_script.cpp
  scanline_steps.cpp
  triangle_pick.cpp
)
# The asset scenes of the source tree, for a rendu run from its build folder (handout_scenes.cpp).
target_compile_definitions(viewer_models PRIVATE RENDU_SOURCE_ASSET_SCENES="${PROJECT_SOURCE_DIR}/assets/scenes")
target_link_libraries(viewer_models PUBLIC app_scene raster PRIVATE rendu_warnings)
