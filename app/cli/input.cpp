#include "app/cli/input.h"

#include "app/io/model_loader.h"
#include "app/io/scene_json.h"
#include "app/scene/default_scene.h"
#include "app/scene/mesh_bounds.h"
#include "app/scene/model_cameras_lights.h"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <tuple>

namespace app {
namespace fs = std::filesystem;

std::vector<fs::path> data_dirs(const Options& options) {
    std::vector<fs::path> dirs(options.data_dirs.begin(), options.data_dirs.end());
    if (const char* env = std::getenv("RENDU_DATA")) {
        std::string list = env;
        for (std::size_t start = 0; start <= list.size();) {
            const std::size_t end = std::min(list.find(':', start), list.size());
            if (end > start) dirs.emplace_back(list.substr(start, end - start));
            start = end + 1;
        }
    }
    return dirs;
}

Scene load_input(const Options& options) {
    Scene scene;
    bool fit = false;
    const bool bare_model = !options.input.empty() && is_model_file(options.input);
    if (options.input.empty()) scene = default_scene();
    else if (bare_model) {
        scene.name = options.input;
        scene.model = load_model(options.input);
        fit = true;  // a bare model comes in any size: frame it
    } else scene = load_scene(options.input, data_dirs(options));
    if (options.render.fit) fit = *options.render.fit;
    if (fit) auto_fit(scene.model);  // moves the file's cameras and lights with the geometry
    if (bare_model)
        if (const std::string w = use_file_light(scene.model, scene.settings.light); !w.empty()) scene.model.warnings.push_back(w);
    if (options.size) std::tie(scene.width, scene.height) = *options.size;
    apply_overrides(options.render, scene);
    return scene;
}

}  // namespace app
