# app_scene: what a frame is made of, with no file and no drawing: models, scenes, render settings, the camera, the
# mesh operations and procedural meshes, the built-in scene, and the texture cache that copies of a scene share.
add_library(app_scene STATIC
  camera.cpp
  default_scene.cpp
  mesh_bounds.cpp
  mesh_transform.cpp
  model_cameras_lights.cpp
  model_textures.cpp
  procedural_meshes.cpp
  texture_cache.cpp
)
target_include_directories(app_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(app_scene PUBLIC raster shaders_cpu PRIVATE rendu_warnings)
