#include "app/headless.h"

#include "app/default_scene.h"
#include "app/depth_image.h"
#include "app/error.h"
#include "app/image_io.h"
#include "app/render_2d.h"
#include "app/scene_json.h"
#include "app/trace.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace app {
namespace fs = std::filesystem;

Scene load_input(const Options& options) {
    Scene scene = options.input.empty() ? default_scene() : load_scene(options.input);
    if (options.size) std::tie(scene.width, scene.height) = *options.size;
    return scene;
}

std::vector<std::string> run_headless(const Options& options) {
    const Scene scene = load_input(options);
    if (options.trace) print_trace(scene, std::cout);

    const bool single_file = options.frames == 1 && is_supported_output(options.out);
    if (!single_file) {
        std::error_code ec;
        fs::create_directories(options.out, ec);
        if (ec || !fs::is_directory(options.out)) throw InputError(options.out + ": cannot create the output folder");
    }
    const bool show_progress = !options.quiet && options.frames > 1 && ::isatty(STDERR_FILENO);
    std::vector<std::string> written;
    for (int i = 0; i < options.frames; ++i) {
        const Frame2D frame = render_2d(scene);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", i);
        const fs::path path = single_file ? fs::path(options.out) : fs::path(options.out) / name;
        write_image(path, frame.color, options.ppm);
        written.push_back(path.string());
        if (!options.depth_out.empty() && i == 0)
            write_image(options.depth_out, depth_to_image(frame.depth, options.depth_mapping, 0.1f, 20.0f), options.ppm);
        if (show_progress) std::fprintf(stderr, "\rrendu: frame %d/%d", i + 1, options.frames);
    }
    if (show_progress) std::fprintf(stderr, "\n");
    return written;
}

}  // namespace app
