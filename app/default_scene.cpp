#include "app/default_scene.h"

#include <cmath>
#include <numbers>

namespace app {

// The handout's 2D chapters on one canvas: a dial of colour-interpolated lines in all octants, a colour triangle
// and three depth-tested triangles crossing each other.
Scene default_scene() {
    Scene s;
    s.width = 160;
    s.height = 100;
    s.background = {1.0f, 1.0f, 1.0f};
    const glm::ivec2 centre{30, 50};
    for (int i = 0; i < 16; ++i) {
        const double a = 2.0 * std::numbers::pi * i / 16.0;
        const glm::ivec2 tip{centre.x + static_cast<int>(std::lround(26 * std::cos(a))), centre.y + static_cast<int>(std::lround(26 * std::sin(a)))};
        const float hue = static_cast<float>(i) / 16.0f;
        s.draws.push_back(LineDraw{centre, tip, {0.0f, 0.0f, 0.0f}, {hue, 1.0f - hue, 0.5f}, {}});
    }
    s.draws.push_back(TriangleDraw{{glm::ivec2{95, 20}, {62, 80}, {70, 8}}, {raster::Color{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {}});
    s.draws.push_back(TriangleDraw{{glm::ivec2{100, 15}, {155, 40}, {110, 90}}, {raster::Color{1, 0.6f, 0}, {1, 0.6f, 0}, {1, 0.6f, 0}},
                                   std::array<float, 3>{-0.5f, 0.5f, 0.0f}});
    s.draws.push_back(TriangleDraw{{glm::ivec2{150, 10}, {145, 92}, {98, 60}}, {raster::Color{0.2f, 0.4f, 1}, {0.2f, 0.4f, 1}, {0.2f, 0.4f, 1}},
                                   std::array<float, 3>{0.6f, -0.4f, 0.1f}});
    s.draws.push_back(TriangleDraw{{glm::ivec2{104, 85}, {128, 8}, {158, 75}}, {raster::Color{0.2f, 0.8f, 0.3f}, {0.2f, 0.8f, 0.3f}, {0.2f, 0.8f, 0.3f}},
                                   std::array<float, 3>{0.0f, 0.7f, -0.6f}});
    return s;
}

}  // namespace app
