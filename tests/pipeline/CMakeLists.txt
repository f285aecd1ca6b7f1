add_executable(test_pipeline
  test_fill_rule.cpp
  test_clipping.cpp
  test_interpolation.cpp
  test_shaders.cpp
  test_lanes.cpp
  test_tiled_back_end.cpp
  test_draw_batch.cpp
  test_lines_points.cpp
  test_multisample.cpp
)
target_link_libraries(test_pipeline PRIVATE shader_pipelines GTest::gtest_main rendu_warnings)
# The tests' own shaders (probe_shaders.h), their pipelines compiled as the project's are (shaders_cpu/CMakeLists.txt).
rendu_pipelines(test_pipeline probes NAMESPACE probes HEADERS tests/pipeline/probe_shaders.h
                TYPES ClipSpaceShader SolidShader FacingShader PositionShader ViewSpaceShader PlaneShader)
gtest_discover_tests(test_pipeline)
# test_thread_determinism: byte-identical colour and depth on 1, 2, 3, 5 and 8 threads, through the shared render
# loop (app::render_frame), so it needs app_render; apart from test_pipeline, which depends on raster/ alone.
add_executable(test_thread_determinism test_thread_determinism.cpp)
target_link_libraries(test_thread_determinism PRIVATE app_render app_io GTest::gtest_main rendu_warnings)
gtest_discover_tests(test_thread_determinism DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
# The same matrix on the portable back end (raster/isa.h), which must be as deterministic as the AVX2 one.
add_test(NAME thread_determinism_baseline_isa COMMAND test_thread_determinism)
set_tests_properties(thread_determinism_baseline_isa PROPERTIES ENVIRONMENT RENDU_ISA=baseline TIMEOUT 120)
