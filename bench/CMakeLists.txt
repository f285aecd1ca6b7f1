# Benchmarks (Google Benchmark). They are not tests: nothing here is registered with ctest; scripts/bench.sh builds
# and runs them. docs/benchmarks.md says what each one measures.
add_executable(bench_pipeline bench_pipeline.cpp)
target_link_libraries(bench_pipeline PRIVATE app_core benchmark::benchmark rendu_warnings)

# Frame time against triangle count and against pixel count, and a cold first frame against a warm one
# (scripts/bench_scaling_plot.py fits and plots its JSON).
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE app_core benchmark::benchmark rendu_warnings)

# Image error against run time of each cheaper way to draw (a plain program: it prints markdown tables).
add_executable(error_vs_time error_vs_time.cpp)
target_link_libraries(error_vs_time PRIVATE app_core rendu_warnings)
target_compile_definitions(error_vs_time PRIVATE RENDU_ASSET_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")

# The OpenGL side is tests/glref's library, defined only when the tests are configured (RENDU_TESTS, added before
# this folder in the top-level CMakeLists.txt).
if(TARGET glref)
  add_executable(bench_vs_llvmpipe bench_vs_llvmpipe.cpp)
  target_link_libraries(bench_vs_llvmpipe PRIVATE app_core glref benchmark::benchmark rendu_warnings)
else()
  message(STATUS "bench: no glref target (RENDU_TESTS=OFF), bench_vs_llvmpipe is not built")
endif()
