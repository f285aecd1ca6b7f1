# app: scenes, loaders, the render loop shared by viewer and headless mode, the command line, the viewer.
add_subdirectory(io)
# rendu report's figure, apart so that PLplot's include folder reaches this one file only.
add_library(app_report_plot STATIC report_plot.cpp)
target_include_directories(app_report_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(app_report_plot PRIVATE rendu::plplot rendu_warnings)
add_library(app_core
  camera.cpp
  cli.cpp
  crash_log.cpp
  default_scene.cpp
  file_camera_light.cpp
  frame_writer.cpp
  depth_image.cpp
  depth_precision.cpp
  headless.cpp
  image_error.cpp
  image_io.cpp
  model_loader.cpp
  render_2d.cpp
  render_3d.cpp
  render_textured.cpp
  render_options.cpp
  renderer.cpp
  report.cpp
  report_scenes.cpp
  scene_3d_json.cpp
  scene_json.cpp
  texture_cache.cpp
  trace.cpp
  trace_3d.cpp
)
target_include_directories(app_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(app_core PUBLIC app_io raster shaders_cpu nlohmann_json::nlohmann_json CLI11::CLI11 rendu::stb PRIVATE rendu::spng app_report_plot rendu_warnings)

add_executable(rendu main.cpp)
target_link_libraries(rendu PRIVATE app_core rendu_warnings)
# backtrace_symbols needs the dynamic symbol table to name our own functions.
set_target_properties(rendu PROPERTIES ENABLE_EXPORTS ON)

# The viewer's step models build always (their tests run without GL); app_viewer only with RENDU_VIEWER and its packages.
add_subdirectory(viewer)
if(TARGET app_viewer)
  target_link_libraries(rendu PRIVATE app_viewer)
  target_compile_definitions(rendu PRIVATE RENDU_HAVE_VIEWER)
endif()
