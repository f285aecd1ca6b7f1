# app/viewer: the interactive viewer (GLFW window, OpenGL 3.3 core presentation, Dear ImGui panels) and, in
# models/ (viewer_models, without GL), the models it shows: the Bresenham and scanline step lists, camera control, input
# replay scripts. viewer_models is built whatever RENDU_VIEWER says, so that its tests always run.
add_subdirectory(models)

if(NOT RENDU_VIEWER)
  return()
endif()

find_package(glfw3 3.3 QUIET)                                  # libglfw3-dev: imported target glfw
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL QUIET)                                     # libgl-dev: OpenGL::GL
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)           # libimgui-dev: -I/usr/include/imgui, -limgui -lstb
find_path(IMGUI_BACKENDS_DIR imgui_impl_glfw.h PATHS /usr/include/imgui/backends NO_DEFAULT_PATH)
if(NOT glfw3_FOUND OR NOT OpenGL_FOUND OR NOT TARGET app_gl OR NOT IMGUI_FOUND OR NOT IMGUI_BACKENDS_DIR)
  message(WARNING "rendu: viewer disabled, missing libglfw3-dev, libgl-dev or libimgui-dev "
                  "(glfw3: ${glfw3_FOUND}, OpenGL: ${OpenGL_FOUND}, imgui: ${IMGUI_FOUND}); rendu will render headless")
  return()
endif()

# The ImGui GLFW and OpenGL3 backends come compiled in Debian's libimgui.a; only the members we reference are linked,
# so its SDL, Vulkan and FreeType backends pull in nothing. The GL 3.3 core entry points come from GLVND's libOpenGL
# (GL_GLEXT_PROTOTYPES), so no loader library is needed.
add_library(app_viewer
  gl_present.cpp
  gl_scene_view.cpp
  overlays.cpp
  panels.cpp
  step_windows.cpp
  viewer.cpp
)
target_include_directories(app_viewer SYSTEM PRIVATE ${IMGUI_BACKENDS_DIR})
target_link_libraries(app_viewer
  PUBLIC viewer_models app_cli app_render app_report
  PRIVATE app_gl
  PRIVATE PkgConfig::IMGUI glfw OpenGL::GL ${CMAKE_DL_LIBS} rendu_warnings)
