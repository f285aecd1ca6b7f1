# app_io: files in and out. OBJ with our own parser, glTF through Debian's tinygltf and our writer, images (PPM,
# PNG through libspng and stb, JPEG through stb; OpenEXR through libopenexr), scene JSON, texture files.
add_library(app_io STATIC
  gltf_loader.cpp
  gltf_writer.cpp
  camera_poses.cpp
  exr_io.cpp
  image_io.cpp
  load_options.cpp
  model_files.cpp
  model_loader.cpp
  obj_loader.cpp
  obj_polygons.cpp
  scene_3d_json.cpp
  scene_json.cpp
  texture_files.cpp
)
target_link_libraries(app_io PUBLIC app_scene nlohmann_json::nlohmann_json rendu::stb
                      PRIVATE rendu::tinygltf rendu::spng OpenEXR::OpenEXR rendu_warnings)
# Two unity files, not one: as one, it took 53 s to compile in the ASan tree, near the 60 s a file may take.
set_target_properties(app_io PROPERTIES UNITY_BUILD_BATCH_SIZE 5)
