// Everything a frame depends on besides the scene's geometry: camera, shading, view mode, pipeline switches.
// The viewer's panels edit these plain structs; the command line and scene files set them; render_frame reads them.
#pragma once

#include "app/scene/model.h"
#include "raster/color.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <thread>

namespace app {

enum class Shading { Unlit, Flat, Gouraud, Phong, Blinn };
enum class ViewMode { Shaded, Wireframe, ShadedWireframe, Depth, Normals, Overdraw };
enum class RasterizerKind { Halfspace, Scanline };
// How a depth image maps depth to gray: view distance stretched over the covered range, or the handout's 255 (z + 1) / 2.
enum class DepthView { Linear, Handout };
// Standard: OpenGL's default, window depth in [0, 1] with near at 0 and a less-than test. Reversed: reversed-Z, near at
// 1 and far at 0 with a greater-than test, which keeps the float z-buffer's precision where distances are large.
enum class DepthMode { Standard, Reversed };

// The handout's Phong coefficients and their defaults (docs/conventions.md, "Phong lighting").
struct PhongParams {
    float ka = 0.2f, kd = 0.8f, ks = 0.6f, shininess = 128.0f;
};

// Which Phong terms to show: the handout's figure 5 shows each alone and their sum.
struct LightingTerms {
    bool ambient = true, diffuse = true, specular = true;
};

struct LightSettings {
    bool headlight = true;            // a point light at the eye (the default)
    bool view_space = true;           // position is in view space (else world space)
    glm::vec3 position{0.0f, 0.0f, 0.0f};
    raster::Color color{1.0f, 1.0f, 1.0f};
};

// Orbit camera (docs/conventions.md): eye = target + d (cos(el) sin(az), sin(el), cos(el) cos(az)); or a look-at.
// A calibrated camera's pinhole intrinsics in pixels, OpenCV's convention: x right, y down, the centre of the
// top-left pixel at (0, 0), so an ideal camera's principal point is ((width - 1) / 2, (height - 1) / 2).
struct Intrinsics {
    float fx = 0.0f, fy = 0.0f, cx = 0.0f, cy = 0.0f;
};

struct CameraSettings {
    float azimuth_deg = 0.0f, elevation_deg = 0.0f, distance = 3.0f;
    glm::vec3 target{0.0f, 0.0f, 0.0f};
    std::optional<glm::vec3> look_at_eye;  // set: look from here at target, with `up`
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    bool perspective = true;
    float fov_deg = 60.0f, near_plane = 0.1f, far_plane = 100.0f;
    float ortho_height = 2.0f;         // for orthographic projection
    bool infinite_far = false;         // perspective: no far plane (far_plane is then unused)
    std::optional<Intrinsics> intrinsics;  // set: the perspective projection is these, not fov_deg and the aspect
};

// How varyings are interpolated. Each rasterizer has its own: halfspace is perspective-correct, as OpenGL; scanline
// interpolates in screen space (affine), as the handout does. Either can be forced.
enum class Interpolation { RasterizersOwn, PerspectiveCorrect, Affine };

struct RenderSettings {
    Shading shading = Shading::Phong;
    ViewMode view = ViewMode::Shaded;
    RasterizerKind rasterizer = RasterizerKind::Halfspace;
    bool cull_back = true;
    Interpolation interpolation = Interpolation::RasterizersOwn;
    int threads = 0;                  // 0 = one per core
    int thread_count() const { return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }
    PhongParams phong;
    LightSettings light;
    LightingTerms terms;
    Filter filter = Filter::Bilinear;
    bool override_filter = false;     // true: `filter` replaces each material's own (--filter, scene "filter")
    bool srgb = false;                // decode colour textures from sRGB, encode the shaded frame to sRGB
    DepthView depth_view = DepthView::Linear;
    raster::Color wireframe_color{1.0f, 1.0f, 1.0f};
    int msaa = 1;                     // samples per pixel: 1, 2, 4, 8 or 16
    bool sample_shading = false;      // with msaa > 1: shade every sample (supersampling), not once per pixel and triangle
    DepthMode depth = DepthMode::Standard;
};

inline bool perspective_correct(const RenderSettings& settings) {
    if (settings.interpolation == Interpolation::RasterizersOwn) return settings.rasterizer == RasterizerKind::Halfspace;
    return settings.interpolation == Interpolation::PerspectiveCorrect;
}

struct FrameStats {
    double ms = 0.0;
    std::uint64_t triangles_in = 0, triangles_clipped = 0, triangles_culled = 0, triangles_drawn = 0;
    std::uint64_t fragments_shaded = 0;
};

}  // namespace app
