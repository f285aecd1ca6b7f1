// The input the command line names: a scene file, a model file or the built-in scene, with the options' overrides.
#pragma once

#include "app/cli/cli.h"
#include "app/scene/scene.h"

#include <filesystem>
#include <vector>

namespace app {

// The scene, model file or built-in scene that the options name, with their overrides applied.
Scene load_input(const Options& options);
// The folders where a scene's relative files are looked up after its own: --data, then RENDU_DATA.
std::vector<std::filesystem::path> data_dirs(const Options& options);

}  // namespace app
