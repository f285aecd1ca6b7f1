// Wavefront OBJ (+ MTL) loading with a strict parser of our own: every error names the file and line
// ("bad.obj:12: face index 0 out of range 1..8"), non-finite vertices and out-of-range indices never pass silently.
// One Mesh per (object, group, material) in order of appearance; only the streams the file has are filled.
#pragma once

#include "app/io/load_options.h"
#include "app/scene/model.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace app {

// Throws InputError (one line, starting with the path) when the file cannot be read or is malformed.
Model load_obj(const std::filesystem::path& path, const LoadOptions& options = {});

// The same on text in memory; `name` prefixes messages, mtllib and map_Kd resolve against `base_dir`.
Model parse_obj(std::string_view text, const std::string& name, const std::filesystem::path& base_dir,
                const LoadOptions& options = {});

}  // namespace app
