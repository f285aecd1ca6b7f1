# app_gl: the GLSL of every shading mode and the compile, link and error checks, for the viewer's OpenGL view, its
# frame presenter and the GL reference tests. OpenGL alone: it links nothing of app/. The GL 3.3 core entry points
# come from GLVND's libOpenGL (GL_GLEXT_PROTOTYPES), so no loader library is needed.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL QUIET COMPONENTS OpenGL)
if(NOT TARGET OpenGL::OpenGL)
  message(STATUS "rendu: no libOpenGL (libgl-dev): no app_gl, no OpenGL view and no GL reference")
  return()
endif()
add_library(app_gl STATIC draw_state.cpp shading_programs.cpp)
target_include_directories(app_gl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(app_gl PRIVATE OpenGL::OpenGL rendu_warnings)
