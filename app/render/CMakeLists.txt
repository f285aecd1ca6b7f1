# app_render: the one render function shared by the viewer and headless mode, and what it draws with: the classic 2D
# drawers, the templated 3D pipeline per shader, depth images, and the --trace printers. It reads and writes no file.
add_library(app_render STATIC
  aov.cpp
  depth_image.cpp
  render_2d.cpp
  render_3d.cpp
  render_textured.cpp
  renderer.cpp
  trace.cpp
  trace_3d.cpp
)
target_link_libraries(app_render PUBLIC app_scene shader_pipelines PRIVATE rendu_warnings)
# trace.cpp prints vectors the handout's way, (r,g,b), and trace_3d.cpp as (x, y, z): each its own operator<<, so
# each its own translation unit.
set_source_files_properties(trace.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
