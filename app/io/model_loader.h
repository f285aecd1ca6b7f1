// Loads a model file by its extension (.obj, .gltf, .glb) and prepares it for rendering: missing normals are
// computed (area-weighted, docs/conventions.md, "Area-weighted normals"). Errors are InputErrors naming the file.
#pragma once

#include "app/scene/model.h"

#include <filesystem>

namespace app {

Model load_model(const std::filesystem::path& path);
bool is_model_file(const std::filesystem::path& path);

}  // namespace app
