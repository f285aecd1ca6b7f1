#include "app/report/report_scenes.h"

#include "app/scene/default_scene.h"
#include "app/scene/mesh_transform.h"
#include "app/scene/model_textures.h"
#include "app/scene/procedural_meshes.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <utility>

namespace app {
namespace {

constexpr float kPi = 3.14159265358979f;

// A flat quad a b c d, counter-clockwise seen from the side its normal points to.
void add_quad(Mesh& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const glm::vec3 n = glm::normalize(glm::cross(b - a, d - a));
    const auto first = static_cast<unsigned>(mesh.positions.size());
    for (const glm::vec3& p : {a, b, c, d}) {
        mesh.positions.push_back(p);
        mesh.normals.push_back(n);
    }
    mesh.triangles.push_back({first, first + 1, first + 2});
    mesh.triangles.push_back({first, first + 2, first + 3});
}

void add_triangle(Mesh& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    const auto first = static_cast<unsigned>(mesh.positions.size());
    for (const glm::vec3& p : {a, b, c}) {
        mesh.positions.push_back(p);
        mesh.normals.push_back(n);
    }
    mesh.triangles.push_back({first, first + 1, first + 2});
}

// Thin quads are seen from either side as the camera moves round them.
int double_sided_material(Model& model, const char* name) {
    Material m;
    m.name = name;
    m.double_sided = true;
    model.materials.push_back(m);
    return static_cast<int>(model.materials.size()) - 1;
}

}  // namespace

Scene checker_horizon_scene() {
    Scene s;
    s.name = "checker_horizon";
    s.background = {0.55f, 0.68f, 0.86f};
    // 16 large quads: affine interpolation bends the checker across each of them, which is what `affine` measures.
    Mesh ground = make_plane(400.0f, 4);
    fill_color(ground, {1.0f, 1.0f, 1.0f});
    s.model.textures.push_back(make_checker_image(16, 512, {0.92f, 0.92f, 0.9f}, {0.08f, 0.12f, 0.35f}));
    Material checker;
    checker.name = "checker";
    checker.base_color_texture = 0;
    checker.filter = Filter::Bilinear;  // the material's own: `default` minifies without mipmaps
    checker.uv_scale = {100.0f, 100.0f};
    s.model.materials.push_back(checker);
    ground.material = 0;
    s.model.meshes.push_back(std::move(ground));

    s.camera.look_at_eye = glm::vec3(0.0f, 1.0f, 0.0f);
    s.camera.target = {0.3f, 0.45f, -6.0f};
    s.camera.fov_deg = 60.0f;
    s.camera.near_plane = 0.05f;
    s.camera.far_plane = 1000.0f;
    s.settings.light.headlight = false;
    s.settings.light.view_space = false;
    s.settings.light.position = {-2.0f, 6.0f, -4.0f};
    return s;
}

Scene thin_features_scene() {
    Scene s;
    s.name = "thin_features";
    s.background = {0.02f, 0.02f, 0.03f};

    Mesh star;
    star.name = "siemens star";
    constexpr int kWedges = 48;
    constexpr float kRadius = 0.85f;
    for (int k = 0; k < kWedges; ++k) {
        const float a0 = 2.0f * kPi * static_cast<float>(k) / kWedges, a1 = a0 + kPi / kWedges;
        add_triangle(star, {0.0f, 0.0f, 0.0f}, {kRadius * std::cos(a0), kRadius * std::sin(a0), 0.0f},
                     {kRadius * std::cos(a1), kRadius * std::sin(a1), 0.0f});
    }
    fill_color(star, {0.95f, 0.95f, 0.9f});
    Mesh disc;
    disc.name = "star backing";
    for (int k = 0; k < kWedges; ++k) {
        const float a0 = 2.0f * kPi * static_cast<float>(k) / kWedges, a1 = 2.0f * kPi * static_cast<float>(k + 1) / kWedges;
        // A hair behind the star: the depth test, not the drawing order, must keep the star in front.
        add_triangle(disc, {0.0f, 0.0f, -0.004f}, {kRadius * std::cos(a0), kRadius * std::sin(a0), -0.004f},
                     {kRadius * std::cos(a1), kRadius * std::sin(a1), -0.004f});
    }
    fill_color(disc, {0.1f, 0.15f, 0.45f});
    for (Mesh* m : {&star, &disc}) {
        apply_rotation(*m, {0.0f, 1.0f, 0.0f}, glm::radians(62.0f));
        apply_translation(*m, {-0.75f, 0.05f, -0.2f});
    }

    Mesh fence;
    fence.name = "fence";
    constexpr int kPosts = 48;
    constexpr float kFenceX = 0.45f, kPostWidth = 0.012f, kNear = 1.2f, kSpacing = 0.28f;
    for (int i = 0; i < kPosts; ++i) {
        const float z = kNear - kSpacing * static_cast<float>(i);
        add_quad(fence, {kFenceX - kPostWidth, -0.9f, z}, {kFenceX + kPostWidth, -0.9f, z}, {kFenceX + kPostWidth, 0.5f, z},
                 {kFenceX - kPostWidth, 0.5f, z});
    }
    // Wires along the fence, seen edge-on more and more as they recede.
    const float far_z = kNear - kSpacing * static_cast<float>(kPosts - 1);
    for (const float y : {-0.6f, -0.25f, 0.1f, 0.42f}) {
        constexpr float kWire = 0.006f;
        add_quad(fence, {kFenceX, y - kWire, kNear}, {kFenceX, y - kWire, far_z}, {kFenceX, y + kWire, far_z}, {kFenceX, y + kWire, kNear});
    }
    fill_color(fence, {0.95f, 0.8f, 0.35f});

    const int material = double_sided_material(s.model, "thin");
    for (Mesh* m : {&star, &disc, &fence}) {
        m->material = material;
        s.model.meshes.push_back(std::move(*m));
    }
    s.camera.look_at_eye = glm::vec3(0.05f, 0.15f, 2.4f);
    s.camera.target = {0.0f, -0.1f, -1.0f};
    s.camera.fov_deg = 55.0f;
    s.camera.near_plane = 0.1f;
    s.camera.far_plane = 50.0f;
    s.settings.light.headlight = false;
    s.settings.light.view_space = false;
    s.settings.light.position = {1.5f, 3.0f, 4.0f};
    return s;
}

Scene phong_sphere_scene() {
    Scene s;
    s.name = "phong_sphere";
    Mesh sphere = make_uv_sphere(32, 64);  // the scene's "builtin": "sphere"
    fill_color(sphere, {1.0f, 0.6f, 0.2f});
    s.model.meshes.push_back(std::move(sphere));
    s.camera.azimuth_deg = 0.0f;
    s.camera.elevation_deg = 0.0f;
    s.camera.distance = 3.0f;
    s.camera.fov_deg = 60.0f;
    s.camera.near_plane = 0.1f;
    s.camera.far_plane = 20.0f;
    s.settings.shading = Shading::Phong;
    s.settings.terms = {true, true, true};
    s.settings.light.headlight = false;
    s.settings.light.view_space = true;
    s.settings.light.position = {-2.0f, 2.5f, 3.0f};
    return s;
}

Scene dense_torus_scene() {
    Scene s;
    s.name = "dense_torus";
    s.background = {0.05f, 0.05f, 0.06f};
    constexpr int kRings = 720, kSides = 240;
    constexpr float kMajor = 1.0f, kMinor = 0.34f;
    Mesh torus;
    torus.name = "ridged torus";
    torus.positions.reserve(static_cast<std::size_t>(kRings) * kSides);
    for (int i = 0; i < kRings; ++i)
        for (int j = 0; j < kSides; ++j) {
            const float u = 2.0f * kPi * static_cast<float>(i) / kRings, v = 2.0f * kPi * static_cast<float>(j) / kSides;
            // Ridges a few pixels apart and finer ones below a pixel: per-vertex and per-face shading lose them.
            const float r = kMinor * (1.0f + 0.06f * std::sin(18.0f * u) * std::sin(6.0f * v) + 0.025f * std::sin(90.0f * u + 30.0f * v));
            torus.positions.push_back({(kMajor + r * std::cos(v)) * std::cos(u), r * std::sin(v), (kMajor + r * std::cos(v)) * std::sin(u)});
        }
    const auto index = [](int i, int j) { return static_cast<unsigned>((i % kRings) * kSides + (j % kSides)); };
    for (int i = 0; i < kRings; ++i)
        for (int j = 0; j < kSides; ++j) {
            // (du, dv) is clockwise seen from outside with this parametrisation, so the corners go i, i, i+1.
            torus.triangles.push_back({index(i, j), index(i, j + 1), index(i + 1, j + 1)});
            torus.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i + 1, j)});
        }
    compute_normals(torus);
    fill_color(torus, {0.25f, 0.7f, 0.62f});
    apply_rotation(torus, {1.0f, 0.0f, 0.0f}, glm::radians(55.0f));
    s.model.meshes.push_back(std::move(torus));
    s.camera.azimuth_deg = 15.0f;
    s.camera.elevation_deg = 10.0f;
    s.camera.distance = 3.3f;
    s.settings.light.headlight = false;
    s.settings.light.view_space = false;
    s.settings.light.position = {2.0f, 3.0f, 4.0f};
    return s;
}

std::vector<ReportScene> builtin_report_scenes() {
    std::vector<ReportScene> scenes;
    scenes.push_back({"builtin", "rendu's built-in scene: sphere, torus and cube on a floor, Phong, a world-space light", default_scene()});
    scenes.push_back({"checker_horizon", "a checker plane to the horizon, the material's filter bilinear (minification)",
                      checker_horizon_scene()});
    scenes.push_back({"thin_features", "a Siemens star at a grazing angle and a fence of thin posts and wires (aliasing)",
                      thin_features_scene()});
    scenes.push_back({"phong_sphere", "the handout's figure 5: Phong sphere, ambient + diffuse + specular (shading)", phong_sphere_scene()});
    scenes.push_back({"dense_torus", "a ridged torus of 345,600 triangles, most below a pixel (small triangles)", dense_torus_scene()});
    return scenes;
}

}  // namespace app
