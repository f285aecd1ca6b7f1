# viewer_models: what the viewer shows, without GL, so that tests drive it headless.
add_library(viewer_models STATIC
  bresenham_steps.cpp
  camera_control.cpp
  frame_diff.cpp
  replay_script.cpp
  scanline_steps.cpp
  triangle_pick.cpp
)
target_link_libraries(viewer_models PUBLIC app_scene raster PRIVATE rendu_warnings)
