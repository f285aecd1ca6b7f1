# app: scenes, loaders, the render loop shared by viewer and headless mode, the command line, the viewer.

# app_scene: the scene and everything that builds it from outside input: the model readers (OBJ with our own parser,
# glTF through Debian's tinygltf) and the glTF writer, images, scene JSON, textures, the camera, the command line.
# It renders nothing, so the fuzz tree (tests/fuzz) builds it without the pipeline's shader instantiations.
add_library(app_scene STATIC
  io/gltf_loader.cpp
  io/gltf_writer.cpp
  io/load_options.cpp
  io/obj_loader.cpp
  mesh_ops.cpp
  image_io.cpp
  model_loader.cpp
  texture_cache.cpp
  camera.cpp
  file_camera_light.cpp
  scene_json.cpp
  scene_3d_json.cpp
  render_options.cpp
  cli.cpp
)
target_include_directories(app_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(app_scene PUBLIC raster shaders_cpu nlohmann_json::nlohmann_json CLI11::CLI11 rendu::stb
                      PRIVATE rendu::tinygltf rendu::spng rendu_warnings)

# rendu report's figure, apart so that PLplot's include folder reaches this one file only.
add_library(app_report_plot STATIC report_plot.cpp)
target_include_directories(app_report_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(app_report_plot PRIVATE rendu::plplot rendu_warnings)
# app_core: the render loop and what it drives: 2D and 3D drawing, headless mode, the report, traces, crash logs.
add_library(app_core
  crash_log.cpp
  default_scene.cpp
  frame_writer.cpp
  depth_image.cpp
  depth_precision.cpp
  headless.cpp
  image_error.cpp
  render_2d.cpp
  render_3d.cpp
  render_textured.cpp
  renderer.cpp
  report.cpp
  report_scenes.cpp
  trace.cpp
  trace_3d.cpp
)
target_include_directories(app_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(app_core PUBLIC app_scene PRIVATE rendu::spng app_report_plot rendu_warnings)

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
