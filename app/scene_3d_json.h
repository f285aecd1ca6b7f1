// The 3D part of a scene file (docs/scene.md): meshes, camera, projection, light, material and render settings.
#pragma once

#include "app/json_node.h"
#include "app/scene.h"

#include <filesystem>

namespace app {

// Reads the 3D keys of `root` into `scene`; mesh files are resolved relative to `base_dir`.
void parse_scene_3d(const Node& root, const std::filesystem::path& base_dir, Scene& scene);

// The names used by scene files and the command line alike.
const std::map<std::string, Shading>& shading_names();
const std::map<std::string, ViewMode>& view_names();
const std::map<std::string, RasterizerKind>& rasterizer_names();
const std::map<std::string, Filter>& filter_names();

}  // namespace app
