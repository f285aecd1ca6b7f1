#include "app/headless/headless.h"

#include "app/cli/frame_output.h"
#include "app/cli/input.h"
#include "app/headless/aov_files.h"
#include "app/headless/frame_writer.h"
#include "app/headless/progress.h"
#include "app/io/gltf_writer.h"
#include "app/io/image_io.h"
#include "app/render/aov.h"
#include "app/render/depth_image.h"
#include "app/render/renderer.h"
#include "app/render/trace.h"
#include "app/render/trace_3d.h"
#include "app/scene/camera.h"
#include "app/scene/error.h"

#include <unistd.h>

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

std::vector<std::string> export_scene_gltf(const Options& options) {
    const Scene scene = load_input(options);
    const GltfExport file = export_gltf(scene.model, scene.camera, scene.settings.light, scene.width, scene.height,
                                        fs::path(options.export_gltf).extension() == ".glb");
    write_file_atomically(options.export_gltf, file.bytes.data(), file.bytes.size());
    return file.warnings;
}

std::vector<std::string> run_headless(const Options& options) {
    const Scene scene = load_input(options);
    // A trajectory gives every frame its pose; without one, N frames orbit the camera through 360 degrees.
    if (!scene.trajectory.empty() && scene.trajectory.size() < static_cast<std::size_t>(options.frames))
        throw InputError(scene.name + ": " + std::to_string(scene.trajectory.size()) + " camera pose" + (scene.trajectory.size() == 1 ? "" : "s") +
                         " for " + std::to_string(options.frames) + " frames: give a pose file with one pose a frame, or fewer --frames");
    if (options.trace) {
        print_trace(scene, std::cout);
        print_trace_3d(scene, std::cout);
    }
    if (!options.trace_pixels.empty()) {
        std::vector<glm::ivec2> pixels;
        for (const auto& [x, y] : options.trace_pixels) {
            // The image's size is known once the scene is read: a usage error still, before any output.
            if (x >= scene.width || y >= scene.height)
                throw UsageError("--trace-pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                                 std::to_string(scene.width) + "x" + std::to_string(scene.height) + " image (x below " +
                                 std::to_string(scene.width) + ", y below " + std::to_string(scene.height) + ")");
            pixels.emplace_back(x, y);
        }
        print_fragment_traces(scene, pixels, std::cout);
    }

    const auto [first, end] = options.frames_to_render();
    const FrameOutput output = options.frame_output();
    const bool to_stdout = output.kind() == FrameOutput::Kind::Stdout;
    if (to_stdout && ::isatty(STDOUT_FILENO) == 1)
        throw InputError("-: stdout is a terminal; --out - is for a pipe (ffmpeg, a file, another program)");
    // A reader that stops early (ffmpeg on an error, head) makes the next write fail with EPIPE, reported as an error
    // naming the frame, rather than killing rendu silently with SIGPIPE.
    if (to_stdout) std::signal(SIGPIPE, SIG_IGN);
    // The scene may ask for buffers too: the same rules as the command line's --aov, once the scene is read.
    if (!scene.aovs.empty() && to_stdout)
        throw UsageError(scene.name + " asks for --aov buffers, which are files beside each frame, and --out - writes none: give --out a file, folder or pattern");
    if (options.aov_png && scene.aovs.empty()) throw UsageError("--aov-png previews the --aov buffers, and none is asked for: add --aov LIST");
    if (!scene.aovs.empty()) check_aov_scene(scene, scene.settings);
    // A folder, or a pattern's folder, exists before its first frame is written (a pattern may put frames in several).
    const auto make_folder = [&](int index) {
        const fs::path folder = output.folder_of(index);
        if (folder.empty()) return;
        std::error_code ec;
        fs::create_directories(folder, ec);
        if (ec || !fs::is_directory(folder)) throw InputError(folder.string() + ": cannot create the output folder");
    };
    if (output.kind() == FrameOutput::Kind::Folder) make_folder(first);
    for (const std::string& warning : scene.model.warnings)
        if (!options.quiet) std::fprintf(stderr, "rendu: warning: %s\n", warning.c_str());
    Progress progress(end - first, ::isatty(STDERR_FILENO) == 1);
    const auto started = std::chrono::steady_clock::now();
    std::vector<std::string> written;
    std::vector<double> frame_ms;
    FrameStats last;
    raster::Framebuffer frame;
    Rgb8Image stdout_rgb;
    // Two frames may wait for the encoder: enough to keep it busy, and a bound on memory at any size.
    FrameWriter writer(2);
    for (int i = first; i < end; ++i) {
        CameraSettings camera = scene.camera;
        if (scene.trajectory.empty()) camera = orbit_step(scene.camera, 360.0f * static_cast<float>(i) / static_cast<float>(options.frames));
        else set_pose(camera, scene.trajectory[static_cast<std::size_t>(i)]);
        last = render_frame(scene, camera, scene.settings, frame);
        frame_ms.push_back(last.ms);
        if (to_stdout) {
            // The header and the samples written as they are, from one buffer kept across frames: no copy of the frame
            // into an encoded file first.
            to_rgb8(frame.color, stdout_rgb);
            const std::string header = ppm_header(stdout_rgb.width, stdout_rgb.height, PpmEncoding::Binary);
            if (std::fwrite(header.data(), 1, header.size(), stdout) != header.size() ||
                std::fwrite(stdout_rgb.rgb.data(), 1, stdout_rgb.rgb.size(), stdout) != stdout_rgb.rgb.size() || std::fflush(stdout) != 0)
                throw InputError("-: cannot write frame " + std::to_string(i) + " to stdout: " + std::strerror(errno));
            written.push_back("-");
        } else {
            if (output.kind() == FrameOutput::Kind::Pattern) make_folder(i);
            const fs::path path = output.path_of(i);
            AovBuffers buffers;
            if (!scene.aovs.empty()) render_aovs(scene, camera, scene.settings, frame, scene.aovs, buffers);
            // A frame's files are written together: when one of them fails, the others written are removed.
            writer.push([path, image = to_rgb8(frame.color), buffers = std::move(buffers), ppm = options.ppm, png = options.png_compression,
                         previews = options.aov_png] {
                write_image(path, image, ppm, png);
                if (buffers.set.empty()) return;
                try {
                    write_aov_files(path, buffers, previews, png);
                } catch (...) {
                    std::error_code ignored;
                    fs::remove(path, ignored);
                    throw;
                }
            });
            written.push_back(path.string());
        }
        if (!options.depth_out.empty() && i == first) {
            write_image(options.depth_out, depth_to_image(frame.depth, options.depth_mapping, camera, scene.settings.depth), options.ppm,
                        options.png_compression);
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (const auto line = progress.frame_done(i + 1 - first, seconds); line && !options.quiet) {
            std::fputs(line->c_str(), stderr);
            std::fflush(stderr);
        }
    }
    writer.finish();
    if (options.render.stats || scene.print_stats) {
        // With the frames on stdout, the statistics go to stderr.
        std::FILE* stats_out = to_stdout ? stderr : stdout;
        std::vector<double> sorted = frame_ms;
        std::sort(sorted.begin(), sorted.end());
        std::fprintf(stats_out, "{\"frames\": %d, \"width\": %d, \"height\": %d, \"ms_median\": %.3f, \"ms_min\": %.3f, \"triangles_in\": %llu, "
                    "\"triangles_clipped\": %llu, \"triangles_culled\": %llu, \"triangles_drawn\": %llu, \"fragments_shaded\": %llu}\n",
                    end - first, frame.width(), frame.height(), sorted[sorted.size() / 2], sorted.front(),
                    static_cast<unsigned long long>(last.triangles_in), static_cast<unsigned long long>(last.triangles_clipped),
                    static_cast<unsigned long long>(last.triangles_culled), static_cast<unsigned long long>(last.triangles_drawn),
                    static_cast<unsigned long long>(last.fragments_shaded));
    }
    return written;
}

}  // namespace app
