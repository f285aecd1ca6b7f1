// The command-line options that set render settings. Each is also a scene key (docs/scene.md); given on the command
// line, it wins over the scene.
#pragma once

#include "app/scene/aov_set.h"
#include "app/scene/render_settings.h"

#include <optional>
#include <string>
#include <vector>

namespace CLI { class App; }

namespace app {

struct Scene;

struct RenderOverrides {
    std::optional<Shading> shading;
    std::optional<ViewMode> view;
    std::optional<RasterizerKind> rasterizer;
    std::optional<bool> cull_back;
    std::optional<int> threads;
    std::string camera;  // "AZ,EL,DIST"
    std::optional<int> file_camera;  // index into the model file's cameras
    std::optional<float> fov, near_plane, far_plane;
    std::string intrinsics;  // "FX,FY,CX,CY" in pixels, OpenCV's convention
    std::string pose;        // 16 (or 12) numbers of a camera-to-world matrix, or a file of one pose a line
    std::string light;   // "X,Y,Z" in view space
    std::optional<float> ka, kd, ks, shininess;
    std::optional<bool> fit;
    std::string texture;  // image file: the albedo texture of every mesh with uvs
    std::optional<Filter> filter;
    std::optional<bool> srgb;
    std::optional<int> msaa;
    bool sample_shading = false;
    std::optional<DepthMode> depth;
    bool infinite_far = false;
    bool stats = false;
    AovSet aov;  // --aov depth,normal,...: the buffers written beside each headless frame
};

void add_render_options(CLI::App& cli, RenderOverrides& o);
// The render options alone, parsed as the command line parses them ({"--msaa", "4", ...}), with its checks and its
// one-line messages: what the library's callers get for the same mistakes. Throws UsageError.
RenderOverrides parse_render_overrides(const std::vector<std::string>& args);
// Throws UsageError for a malformed value (e.g. --camera 1,2).
void apply_overrides(const RenderOverrides& o, Scene& scene);

}  // namespace app
