# app_headless: --frames without a window or a GL context, the frame writer's thread, progress on stderr, --export-gltf.
add_library(app_headless STATIC
  frame_writer.cpp
  headless.cpp
  progress.cpp
)
target_link_libraries(app_headless PUBLIC app_cli app_render PRIVATE rendu_warnings)
