# app_cli: the command line (CLI11), the render settings it overrides, the input it names (a scene, a model or the
# built-in scene, loaded), and the crash log main installs.
add_library(app_cli STATIC
  cli.cpp
  crash_log.cpp
  frame_output.cpp
  input.cpp
  render_overrides.cpp
)
target_link_libraries(app_cli PUBLIC app_io CLI11::CLI11 PRIVATE rendu_warnings)
# Two unity files, not one: its two CLI11 files took 49 s as one in the ASan tree, near the 60 s a file may take.
set_target_properties(app_cli PROPERTIES UNITY_BUILD_BATCH_SIZE 2)
