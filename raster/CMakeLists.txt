# raster: the pipeline and nothing else. No I/O, no window; depends on GLM only.
add_library(raster
  error.cpp
  bresenham.cpp
  drawer.cpp
  lines_points.cpp
  texture.cpp
  thread_pool.cpp
)
target_include_directories(raster PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(raster PUBLIC rendu::glm Threads::Threads PRIVATE rendu_warnings)
