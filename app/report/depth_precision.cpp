#include "app/report/depth_precision.h"

#include "app/render/renderer.h"
#include "app/scene/scene.h"

#include <cmath>

namespace app {
namespace {

constexpr int kSize = 48;

// A square facing the eye at `distance` along -Z, filling 80% of the 60-degree view, in one colour.
Mesh facing_quad(float distance, glm::vec3 color) {
    const float h = 0.8f * distance * std::tan(0.5f * 60.0f * 3.14159265f / 180.0f);
    Mesh m;
    m.positions = {{-h, -h, -distance}, {h, -h, -distance}, {h, h, -distance}, {-h, h, -distance}};
    m.colors.assign(4, color);
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

}  // namespace

bool resolves_gap(const DepthPrecisionCase& c, DepthMode mode, bool infinite_far, double relative_gap) {
    Scene scene;
    scene.width = scene.height = kSize;
    // In double, then to float: the back quad's distance is the nearest float above distance (1 + gap).
    const float back = static_cast<float>(static_cast<double>(c.distance) * (1.0 + relative_gap));
    if (!(back > c.distance)) return false;  // the gap is below float resolution of the positions themselves
    scene.model.meshes = {facing_quad(back, {0.0f, 1.0f, 0.0f}), facing_quad(c.distance, {1.0f, 0.0f, 0.0f})};
    scene.camera.look_at_eye = glm::vec3(0.0f);
    scene.camera.target = {0.0f, 0.0f, -1.0f};
    scene.camera.fov_deg = 60.0f;
    scene.camera.near_plane = c.near_plane;
    scene.camera.far_plane = c.far_plane;
    scene.camera.infinite_far = infinite_far;
    scene.settings.shading = Shading::Unlit;
    scene.settings.depth = mode;
    scene.settings.threads = 1;
    raster::Framebuffer frame;
    render_frame(scene, scene.camera, scene.settings, frame);
    int front = 0, drawn = 0;
    for (std::size_t i = 0; i < frame.color.size(); ++i) {
        const raster::Rgba8 p = frame.color.data()[i];
        drawn += p.r > 0 || p.g > 0;
        front += p.r > 0;
    }
    return drawn > 0 && front >= 0.999 * drawn;
}

double smallest_resolved_gap(const DepthPrecisionCase& c, DepthMode mode, bool infinite_far) {
    // Downward from 1e-1 in steps of 10^(1/16), stopping at the first gap not resolved: below the resolution, two
    // depths still land on different floats now and then, so a bisection could stop on such a lucky gap.
    constexpr int kStepsPerDecade = 16;
    double resolved = 1.0;
    for (int i = kStepsPerDecade; i <= 9 * kStepsPerDecade; ++i) {
        const double gap = std::pow(10.0, -static_cast<double>(i) / kStepsPerDecade);
        if (!resolves_gap(c, mode, infinite_far, gap)) return resolved;
        resolved = gap;
    }
    return resolved;
}

std::vector<DepthPrecisionCase> depth_precision_cases() {
    return {{0.1f, 100.0f, 1.0f},  {0.1f, 100.0f, 50.0f},  {1e-2f, 1e3f, 10.0f},   {1e-2f, 1e3f, 500.0f},
            {1e-3f, 1e4f, 10.0f},  {1e-3f, 1e4f, 5000.0f}, {1e-4f, 1e6f, 10.0f},   {1e-4f, 1e6f, 5e5f}};
}

std::vector<DepthPrecisionRow> measure_depth_precision(const std::vector<DepthPrecisionCase>& cases) {
    std::vector<DepthPrecisionRow> rows;
    for (const DepthPrecisionCase& c : cases)
        rows.push_back({c, smallest_resolved_gap(c, DepthMode::Standard, false), smallest_resolved_gap(c, DepthMode::Reversed, false),
                        smallest_resolved_gap(c, DepthMode::Reversed, true)});
    return rows;
}

}  // namespace app
