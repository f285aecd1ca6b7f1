// Reads a scene from JSON (docs/scene.md). Every problem is an InputError naming the file, the key path and what
// was expected, e.g. "a.json: draw[2].triangle.p: expected 3 points".
#pragma once

#include "app/scene/scene.h"

#include <filesystem>
#include <string_view>
#include <vector>

namespace app {

// Relative file paths in the scene are looked up beside it, then in `data_dirs` in turn.
Scene load_scene(const std::filesystem::path& path, const std::vector<std::filesystem::path>& data_dirs = {});
Scene parse_scene(std::string_view text, const std::string& name, const std::vector<std::filesystem::path>& data_dirs = {});

inline constexpr int kMaxImageSide = 16384;

}  // namespace app
