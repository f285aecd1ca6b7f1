add_executable(test_pipeline
  test_fill_rule.cpp
  test_clipping.cpp
  test_interpolation.cpp
  test_shaders.cpp
  test_lines_points.cpp
)
target_link_libraries(test_pipeline PRIVATE raster shaders_cpu GTest::gtest_main rendu_warnings)
gtest_discover_tests(test_pipeline)
