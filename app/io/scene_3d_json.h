// The 3D part of a scene file (docs/scene.md): meshes, camera, projection, light, material and render settings.
#pragma once

#include "app/io/json_node.h"
#include "app/scene/scene.h"

#include <filesystem>
#include <vector>

namespace app {

// Where a scene's relative file paths are looked up: beside the scene first, then in each data folder in turn
// (--data, RENDU_DATA). A scene can so name data it does not ship, such as the handout's dino.obj.
struct FileSearch {
    std::filesystem::path scene_dir;
    std::vector<std::filesystem::path> data_dirs;

    // The file that `key`, a path string, names. Fails on `key` when no candidate exists.
    std::filesystem::path find(const Node& key) const;
};

// Reads the 3D keys of `root` into `scene`.
void parse_scene_3d(const Node& root, const FileSearch& files, Scene& scene);

// The names used by scene files and the command line alike.
const std::map<std::string, Shading>& shading_names();
const std::map<std::string, ViewMode>& view_names();
const std::map<std::string, RasterizerKind>& rasterizer_names();
const std::map<std::string, Filter>& filter_names();
const std::map<std::string, DepthMode>& depth_mode_names();
// Multisampling needs the half-space rasterizer and 1, 2, 4, 8 or 16 samples; throws UsageError naming `where`.
void check_multisampling(const RenderSettings& settings, const std::string& where);

}  // namespace app
