# test_raster: the classic algorithms of raster/ against brute-force references (reference_raster.h).
add_executable(test_raster
  test_bresenham.cpp
  test_line_interpolation.cpp
  test_triangle_scanline.cpp
  test_drawer.cpp
  test_image.cpp
  test_block_raster.cpp
  test_parallel.cpp
)
target_link_libraries(test_raster PRIVATE raster GTest::gtest_main rendu_warnings)
gtest_discover_tests(test_raster DISCOVERY_TIMEOUT 30)
