# shaders_cpu: shaders as plain C++ types, header-only, over raster.
add_library(shaders_cpu INTERFACE)
target_link_libraries(shaders_cpu INTERFACE raster)
