# raster: the pipeline and nothing else. No I/O, no window; depends on GLM, and on oneTBB for its threads.
add_library(raster
  error.cpp
  draw.cpp
  triangle_edges.cpp
  bresenham.cpp
  drawer.cpp
  lines_points.cpp
  texture.cpp
  texture_lanes.cpp
  isa.cpp
  framebuffer.cpp
  multisample.cpp
  tile_clear.cpp
  parallel.cpp
)
target_include_directories(raster PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
if(RENDU_SANITIZE_THREAD)
  target_compile_definitions(raster PRIVATE RENDU_PARALLEL_STD_THREADS)   # parallel.cpp says why
  target_link_libraries(raster PUBLIC rendu::glm Threads::Threads PRIVATE rendu_warnings)
else()
  target_link_libraries(raster PUBLIC rendu::glm Threads::Threads PRIVATE TBB::tbb rendu_warnings)
endif()
