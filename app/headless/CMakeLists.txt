# app_headless: --frames without a window or a GL context, the frame writer's thread, progress on stderr, the --aov
# buffers' files, --export-gltf.
add_library(app_headless STATIC
  aov_files.cpp
  frame_writer.cpp
  headless.cpp
  progress.cpp
)
target_link_libraries(app_headless PUBLIC app_cli app_render PRIVATE rendu_warnings)
