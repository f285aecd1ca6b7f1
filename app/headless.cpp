#include "app/headless.h"

#include "app/default_scene.h"
#include "app/depth_image.h"
#include "app/error.h"
#include "app/file_camera_light.h"
#include "app/image_io.h"
#include "app/io/gltf_writer.h"
#include "app/mesh_ops.h"
#include "app/model_loader.h"
#include "app/renderer.h"
#include "app/scene_json.h"
#include "app/trace.h"
#include "app/trace_3d.h"

#include <unistd.h>

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace app {
namespace fs = std::filesystem;

// The camera turned by `degrees` about the vertical axis through its target; an explicit eye turns with it.
static CameraSettings orbit_step(CameraSettings camera, float degrees) {
    camera.azimuth_deg += degrees;
    if (camera.look_at_eye) {
        const float a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
        const glm::vec3 d = *camera.look_at_eye - camera.target;
        camera.look_at_eye = camera.target + glm::vec3(c * d.x + s * d.z, d.y, -s * d.x + c * d.z);
    }
    return camera;
}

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

std::vector<std::string> export_scene_gltf(const Options& options) {
    const Scene scene = load_input(options);
    const GltfExport file = export_gltf(scene.model, scene.camera, scene.settings.light, scene.width, scene.height,
                                        fs::path(options.export_gltf).extension() == ".glb");
    write_file_atomically(options.export_gltf, file.bytes.data(), file.bytes.size());
    return file.warnings;
}

std::vector<std::string> run_headless(const Options& options) {
    const Scene scene = load_input(options);
    if (options.trace) {
        print_trace(scene, std::cout);
        print_trace_3d(scene, std::cout);
    }
    if (!options.trace_pixels.empty()) {
        std::vector<glm::ivec2> pixels;
        for (const auto& [x, y] : options.trace_pixels) pixels.emplace_back(x, y);
        print_fragment_traces(scene, pixels, std::cout);
    }

    const bool single_file = options.frames == 1 && is_supported_output(options.out);
    if (!single_file) {
        std::error_code ec;
        fs::create_directories(options.out, ec);
        if (ec || !fs::is_directory(options.out)) throw InputError(options.out + ": cannot create the output folder");
    }
    const bool show_progress = !options.quiet && options.frames > 1 && ::isatty(STDERR_FILENO);
    for (const std::string& warning : scene.model.warnings)
        if (!options.quiet) std::fprintf(stderr, "rendu: warning: %s\n", warning.c_str());
    std::vector<std::string> written;
    std::vector<double> frame_ms;
    FrameStats last;
    raster::Framebuffer frame;
    for (int i = 0; i < options.frames; ++i) {
        // N frames orbit the camera through 360 degrees.
        CameraSettings camera = orbit_step(scene.camera, 360.0f * static_cast<float>(i) / static_cast<float>(options.frames));
        last = render_frame(scene, camera, scene.settings, frame);
        frame_ms.push_back(last.ms);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", i);
        const fs::path path = single_file ? fs::path(options.out) : fs::path(options.out) / name;
        write_image(path, to_rgb8(frame.color), options.ppm);
        written.push_back(path.string());
        if (!options.depth_out.empty() && i == 0) {
            // The handout's 2D primitives keep NDC z; the 3D pipeline stores window depth, (z + 1) / 2.
            raster::DepthImage ndc(frame.width(), frame.height());
            for (std::size_t k = 0; k < ndc.size(); ++k) ndc.data()[k] = 2.0f * frame.depth.data()[k] - 1.0f;
            write_image(options.depth_out, depth_to_image(ndc, options.depth_mapping, camera.near_plane, camera.far_plane), options.ppm);
        }
        if (show_progress) std::fprintf(stderr, "\rrendu: frame %d/%d", i + 1, options.frames);
    }
    if (show_progress) std::fprintf(stderr, "\n");
    if (options.render.stats || scene.print_stats) {
        std::vector<double> sorted = frame_ms;
        std::sort(sorted.begin(), sorted.end());
        std::printf("{\"frames\": %d, \"width\": %d, \"height\": %d, \"ms_median\": %.3f, \"ms_min\": %.3f, \"triangles_in\": %llu, "
                    "\"triangles_clipped\": %llu, \"triangles_culled\": %llu, \"triangles_drawn\": %llu, \"fragments_shaded\": %llu}\n",
                    options.frames, frame.width(), frame.height(), sorted[sorted.size() / 2], sorted.front(),
                    static_cast<unsigned long long>(last.triangles_in), static_cast<unsigned long long>(last.triangles_clipped),
                    static_cast<unsigned long long>(last.triangles_culled), static_cast<unsigned long long>(last.triangles_drawn),
                    static_cast<unsigned long long>(last.fragments_shaded));
    }
    return written;
}

}  // namespace app
