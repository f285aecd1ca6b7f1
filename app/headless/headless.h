// --frames N: render without a window or a GL context (no display needed) and write the frames.
#pragma once

#include "app/cli/cli.h"
#include "app/scene/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace app {

// --export-gltf: writes the loaded scene as glTF (atomically); returns the warnings, what the file leaves out.
std::vector<std::string> export_scene_gltf(const Options& options);
// Returns the paths written.
std::vector<std::string> run_headless(const Options& options);

}  // namespace app
