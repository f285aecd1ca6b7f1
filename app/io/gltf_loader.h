// glTF 2.0 loading (.gltf with external, embedded or data-URI buffers, and .glb) through Debian's tinygltf, with
// the validation tinygltf skips: every accessor, buffer view, index and node reference is range-checked before it
// is read, so a malformed file gives one InputError line ("file.gltf: accessor 3: ...") and never a wild read.
// The default scene is flattened into one Mesh per (node, primitive) with world_from_model set from the hierarchy.
#pragma once

#include "app/io/load_options.h"
#include "app/scene/model.h"

#include <filesystem>

namespace app {

// Throws InputError (one line, starting with the path) when the file cannot be read, is malformed, or has
// nothing to draw. Skipped primitives, dropped non-finite triangles and unreadable images become warnings.
Model load_gltf(const std::filesystem::path& path, const LoadOptions& options = {});

}  // namespace app
