# app_io: model loading (OBJ with our own parser, glTF through Debian's tinygltf), mesh operations and procedural meshes.
find_package(TinyGLTF REQUIRED)   # libtinygltf-dev: a SHARED library that holds TINYGLTF_IMPLEMENTATION; never define it here

add_library(app_io STATIC
  gltf_loader.cpp
  gltf_writer.cpp
  load_options.cpp
  obj_loader.cpp
  ../mesh_ops.cpp
)
target_include_directories(app_io PUBLIC ${PROJECT_SOURCE_DIR})
# app_core provides read_image (image_io.cpp) for OBJ map_Kd textures; app_core links app_io in turn, a cycle
# CMake resolves for static libraries by repeating them on the link line.
target_link_libraries(app_io PUBLIC raster rendu::stb PRIVATE TinyGLTF::TinyGLTF app_core rendu_warnings)
