# raster: the pipeline and nothing else. No I/O, no window; depends on GLM only.
add_library(raster
  error.cpp
  bresenham.cpp
  drawer.cpp
  texture.cpp
)
target_include_directories(raster PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(raster PUBLIC rendu::glm PRIVATE rendu_warnings)
