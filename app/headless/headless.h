// --frames N: render without a window or a GL context (no display needed) and write the frames.
#pragma once

#include "app/cli.h"
#include "app/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace app {

// The scene, model file or built-in scene that the options name, with their overrides applied.
Scene load_input(const Options& options);
// The folders where a scene's relative files are looked up after its own: --data, then RENDU_DATA.
std::vector<std::filesystem::path> data_dirs(const Options& options);
// --export-gltf: writes the loaded scene as glTF (atomically); returns the warnings, what the file leaves out.
std::vector<std::string> export_scene_gltf(const Options& options);
// Returns the paths written.
std::vector<std::string> run_headless(const Options& options);

}  // namespace app
