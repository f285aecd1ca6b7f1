# Benchmarks (Google Benchmark). They are not tests: nothing here is registered with ctest; scripts/bench.sh builds
# and runs them. docs/benchmarks.md says what each one measures.
add_executable(bench_pipeline bench_pipeline.cpp)
target_link_libraries(bench_pipeline PRIVATE app_render app_io app_report benchmark::benchmark rendu_warnings)

# The fragment stage's arithmetic at 8 and 16 lanes, per instruction set: whether wider lanes pay before the back
# end is widened to them.
add_executable(bench_lane_width bench_lane_width.cpp)
target_link_libraries(bench_lane_width PRIVATE shaders_cpu benchmark::benchmark rendu_warnings)

# Frame time against triangle count and against pixel count, and a cold first frame against a warm one
# (scripts/bench_scaling_plot.py fits and plots its JSON).
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE app_render app_io benchmark::benchmark rendu_warnings)

# The OpenGL side is tests/glref's library, defined only when the tests are configured (RENDU_TESTS, added before
# this folder in the top-level CMakeLists.txt).
if(TARGET glref)
  add_executable(bench_vs_llvmpipe bench_vs_llvmpipe.cpp)
  target_link_libraries(bench_vs_llvmpipe PRIVATE app_render app_io glref benchmark::benchmark rendu_warnings)
else()
  message(STATUS "bench: no glref target (RENDU_TESTS=OFF), bench_vs_llvmpipe is not built")
endif()

# The library's render call from C++ (bench_python.py times the Python module's against it, side by side).
if(TARGET rendu_library)
  add_executable(bench_library bench_library.cpp)
  target_link_libraries(bench_library PRIVATE rendu::rendu benchmark::benchmark rendu_warnings)
endif()
