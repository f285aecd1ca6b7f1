# glref: the OpenGL (Mesa llvmpipe, headless EGL) reference renderer, and the tests that compare rendu with it.
# The library needs only GLM and app/gl's shading programs from rendu, so a benchmark can link it too.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

add_library(glref STATIC gl_reference.cpp)
target_include_directories(glref PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(glref PRIVATE GL_GLEXT_PROTOTYPES)   # libOpenGL exports the 3.3 core entry points
target_link_libraries(glref PUBLIC rendu::glm PRIVATE app_gl OpenGL::OpenGL OpenGL::EGL rendu_warnings)

add_executable(test_glref_fill_rule test_fill_rule.cpp)
target_link_libraries(test_glref_fill_rule PRIVATE glref GTest::gtest_main rendu_warnings)
gtest_discover_tests(test_glref_fill_rule TEST_PREFIX "glref." PROPERTIES TIMEOUT 60)

add_executable(test_glref_vs_gl test_vs_gl.cpp)
target_link_libraries(test_glref_vs_gl PRIVATE glref app_render app_scene raster shaders_cpu GTest::gtest_main rendu_warnings)
gtest_discover_tests(test_glref_vs_gl TEST_PREFIX "glref." PROPERTIES TIMEOUT 120)

add_executable(test_glref_lines test_gl_lines.cpp)
target_link_libraries(test_glref_lines PRIVATE glref raster GTest::gtest_main rendu_warnings)
gtest_discover_tests(test_glref_lines TEST_PREFIX "glref." PROPERTIES TIMEOUT 120)
