// A scene as the user writes it (docs/scene.md). The 2D part is the handout's §2-5: primitives in pixel coordinates,
// drawn in list order with the classic algorithms.
#pragma once

#include "app/scene/aov_set.h"
#include "app/scene/model.h"
#include "app/scene/render_settings.h"
#include "app/scene/texture_cache.h"
#include "raster/color.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace app {

struct PointDraw {
    glm::ivec2 p;
    raster::Color c;
    std::optional<float> z;
};
struct LineDraw {
    glm::ivec2 p0, p1;
    raster::Color c0, c1;
    std::optional<std::array<float, 2>> z;
};
// `values`: one number per vertex (the handout's 0, 1, 2 of §4.1) that --trace carries through the scanline table in
// place of the colours; the image does not use them.
struct WireframeDraw {
    std::array<glm::ivec2, 3> p;
    raster::Color c;
    std::optional<std::array<float, 3>> values;
};
struct TriangleDraw {
    std::array<glm::ivec2, 3> p;
    std::array<raster::Color, 3> c;
    std::optional<std::array<float, 3>> z;
    std::optional<std::array<float, 3>> values;
};
using Draw2D = std::variant<PointDraw, LineDraw, WireframeDraw, TriangleDraw>;

// 2D primitives are drawn first, in list order, then the 3D models over them with the scene's camera and settings.
struct Scene {
    std::string name = "built-in";  // file path, for messages
    int width = 640, height = 480;
    raster::Color background{0.0f, 0.0f, 0.0f};
    std::vector<Draw2D> draws;
    Model model;                    // 3D content; empty for a 2D scene
    CameraSettings camera;
    // Camera-to-world poses in OpenCV's axes (--pose, scene key "pose" or "poses"): headless frame i looks from pose i
    // instead of orbiting; `camera` holds the first.
    std::vector<glm::mat4> trajectory;
    RenderSettings settings;
    AovSet aovs;                    // scene key "aov" (--aov): the buffers headless frames write beside the colour
    bool print_stats = false;       // scene key "stats" (--stats): one JSON line of frame statistics after headless frames
    // The model's textures with their mip chains, built on first use; copies of the scene share it.
    std::shared_ptr<TextureCache> textures = std::make_shared<TextureCache>();

    bool has_3d() const { return !model.meshes.empty(); }
};

}  // namespace app
