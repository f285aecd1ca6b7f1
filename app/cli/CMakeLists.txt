# app_cli: the command line (CLI11), the render settings it overrides, the input it names (a scene, a model or the
# built-in scene, loaded), and the crash log main installs.
add_library(app_cli STATIC
  cli.cpp
  crash_log.cpp
  input.cpp
  render_overrides.cpp
)
target_link_libraries(app_cli PUBLIC app_io CLI11::CLI11 PRIVATE rendu_warnings)
