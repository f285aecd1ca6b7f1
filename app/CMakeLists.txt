# app: one folder per layer, each its own library, each depending only on the layers listed before it
# (docs/architecture.md):
#   scene/    app_scene     model, scene, settings, camera, mesh operations, procedural meshes, the texture cache
#   io/       app_io        OBJ and glTF read and write, images, scene JSON, texture files
#   render/   app_render    render_frame: 2D, 3D and textured draws, depth images, traces
#   cli/      app_cli       the command line, its render overrides, the input it names, the crash log
#   headless/ app_headless  --frames: rendering without a window, the frame writer
#   report/   app_report    `rendu report`: image error against time, depth precision
#   gl/       app_gl        the GLSL of every shading mode, compile, link and error checks; OpenGL alone, none of app/
#   viewer/   app_viewer    the window, panels and GL views; viewer/models/ (viewer_models) its GL-free models
#   api/      rendu_library librendu: include/rendu/rendu.h over cli and render, the installed CMake package
#   python/   rendu_python  the Python module `rendu` over the same interface
# app_cli needs scene and io only, not render: the fuzz tree (tests/fuzz) builds it without the pipeline's shaders.
# Each library of app/ compiles as one translation unit (a unity build): its files parse the same headers (GLM, the
# standard library, CLI11, nlohmann-json), once instead of once a file (docs/build.md).
set(CMAKE_UNITY_BUILD ON)
set(CMAKE_UNITY_BUILD_BATCH_SIZE 0)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(headless)
add_subdirectory(report)
add_subdirectory(gl)
# The viewer's step models build always (their tests run without GL); app_viewer only with RENDU_VIEWER and its packages.
add_subdirectory(viewer)
add_subdirectory(api)
if(RENDU_PYTHON AND NOT (RENDU_SANITIZE OR RENDU_SANITIZE_THREAD OR RENDU_FUZZ))
  add_subdirectory(python)
endif()

add_executable(rendu main.cpp)
target_link_libraries(rendu PRIVATE app_headless app_report rendu_warnings)
# backtrace_symbols needs the dynamic symbol table to name our own functions.
set_target_properties(rendu PROPERTIES ENABLE_EXPORTS ON)
if(TARGET app_viewer)
  target_link_libraries(rendu PRIVATE app_viewer)
  target_compile_definitions(rendu PRIVATE RENDU_HAVE_VIEWER)
endif()
