// A model file's cameras and lights as rendu's camera and light: the conversion, and pictures through them.
#include "app/io/image_io.h"
#include "app/io/model_loader.h"
#include "app/render/renderer.h"
#include "app/scene/mesh_transform.h"
#include "app/scene/model_cameras_lights.h"
#include "app/scene/procedural_meshes.h"

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include <filesystem>

namespace {

namespace fs = std::filesystem;

// A unit quad [-1, 1]^2 in the plane z = 0, facing +Z, white.
app::Model quad_facing_z() {
    app::Mesh plane = app::make_plane(2.0f);
    app::apply_rotation(plane, {1, 0, 0}, glm::radians(90.0f));  // +Y normal to +Z
    app::fill_color(plane, raster::Color(1.0f));
    app::Model model;
    model.source = "quad";
    model.meshes.push_back(std::move(plane));
    return model;
}

app::Rgb8Image render(const app::Scene& scene) {
    raster::Framebuffer frame;
    app::render_frame(scene, scene.camera, scene.settings, frame);
    return app::to_rgb8(frame.color);
}

int red_at(const app::Rgb8Image& image, int x, int y) { return image.rgb[3 * (static_cast<std::size_t>(y) * image.width + x)]; }

TEST(FileCamera, LooksDownItsMinusZWithItsUp) {
    app::CameraDesc c;
    c.yfov = glm::radians(40.0f);
    c.znear = 0.5f;
    c.zfar = 0.0f;  // infinite
    // At (3, 0, 0), turned 90° about Y: its -Z looks along world -X, towards the quad at the origin.
    c.world_from_camera = glm::rotate(glm::translate(glm::mat4(1.0f), {3, 0, 0}), glm::radians(90.0f), glm::vec3(0, 1, 0));
    const app::CameraSettings s = app::camera_from_file(c, quad_facing_z());
    ASSERT_TRUE(s.look_at_eye.has_value());
    EXPECT_NEAR(glm::length(*s.look_at_eye - glm::vec3(3, 0, 0)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(s.target - glm::vec3(0, 0, 0)), 0.0f, 1e-5f);  // the axis point nearest the centre
    EXPECT_NEAR(glm::length(s.up - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
    EXPECT_TRUE(s.perspective);
    EXPECT_FLOAT_EQ(s.fov_deg, 40.0f);
    EXPECT_FLOAT_EQ(s.near_plane, 0.5f);
    EXPECT_FLOAT_EQ(s.far_plane, 0.5e6f);
    // The viewer's label: still looking through it, until the lens or the eye moves.
    EXPECT_TRUE(app::looks_through(s, c));
    app::CameraSettings moved = s;
    moved.fov_deg = 41.0f;
    EXPECT_FALSE(app::looks_through(moved, c));
    moved = s;
    moved.look_at_eye.reset();
    EXPECT_FALSE(app::looks_through(moved, c));

    c.perspective = false;
    c.ymag = 1.5f;
    c.zfar = 20.0f;
    const app::CameraSettings o = app::camera_from_file(c, quad_facing_z());
    EXPECT_FALSE(o.perspective);
    EXPECT_FLOAT_EQ(o.ortho_height, 3.0f);
    EXPECT_FLOAT_EQ(o.far_plane, 20.0f);
}

// Cameras.gltf: the unit square [0, 1]^2 tilted 45.04° back about X (its quaternion), and an orthographic camera (ymag 1) at
// (0.5, 0.5, 3). Unfitted, the square spans view x in [-0.5, 0.5] and view y in [-0.5, cos 45.04° - 0.5]: on a
// 200 x 200 image, columns 50..149 and rows from 200 (1 - 0.2066) / 2 = 79.3 to 150: pixel centres 79.5 to 149.5.
TEST(FileCamera, CamerasGltfOrthographicCoversTheAnalyticRectangle) {
    const fs::path path = fs::path(RENDU_SHARED_DIR) / "models/gltf/Cameras/Cameras.gltf";
    if (!fs::exists(path)) GTEST_SKIP() << path << " not found";
    app::Scene scene;
    scene.width = scene.height = 200;
    scene.model = app::load_model(path);
    ASSERT_EQ(scene.model.cameras.size(), 2u);
    scene.settings.cull_back = false;
    scene.camera = app::camera_from_file(scene.model.cameras[1], scene.model);
    const app::Rgb8Image ortho = render(scene);
    int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1, covered = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x)
            if (red_at(ortho, x, y) > 0) {
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
                ++covered;
            }
    EXPECT_EQ(x0, 50);
    EXPECT_EQ(x1, 149);
    EXPECT_EQ(y0, 79);
    EXPECT_EQ(y1, 149);
    EXPECT_EQ(covered, 100 * 71);

    // The perspective camera sees the far (top) edge narrower than the near one.
    scene.camera = app::camera_from_file(scene.model.cameras[0], scene.model);
    const app::Rgb8Image persp = render(scene);
    auto row_width = [&](int y) {
        int n = 0;
        for (int x = 0; x < 200; ++x) n += red_at(persp, x, y) > 0;
        return n;
    };
    int top = -1, bottom = -1;
    for (int y = 0; y < 200; ++y)
        if (row_width(y) > 0) {
            if (top < 0) top = y;
            bottom = y;
        }
    ASSERT_GT(bottom, top + 10);
    EXPECT_LT(row_width(top + 2), row_width(bottom - 2));
}

TEST(FileLight, DirectionalShinesAlongItsMinusZ) {
    const app::Model model = quad_facing_z();
    app::LightDesc d;
    d.kind = app::LightDesc::Kind::Directional;
    d.color = raster::Color(1.0f, 0.5f, 0.25f);
    d.world_from_light = glm::rotate(glm::mat4(1.0f), glm::radians(60.0f), glm::vec3(0, 1, 0));
    std::string note;
    const app::LightSettings s = app::light_from_file(d, model, note);
    EXPECT_TRUE(note.empty());
    EXPECT_FALSE(s.headlight);
    EXPECT_FALSE(s.view_space);
    EXPECT_EQ(s.color, d.color);
    // From any point of the model the light lies along +(sin 60°, 0, cos 60°), to float rounding.
    for (const glm::vec3 p : {glm::vec3(-1, -1, 0), glm::vec3(1, 1, 0), glm::vec3(0, 0, 0)}) {
        const glm::vec3 to_light = glm::normalize(s.position - p);
        EXPECT_NEAR(glm::dot(to_light, glm::vec3(std::sin(glm::radians(60.0f)), 0.0f, 0.5f)), 1.0f, 1e-6f);
    }
}

TEST(FileLight, PointAndSpotSitAtTheirPositionASpotSaysItsConeIsLeftOut) {
    app::LightDesc p;
    p.world_from_light = glm::translate(glm::mat4(1.0f), {1, 2, 3});
    std::string note;
    EXPECT_EQ(app::light_from_file(p, quad_facing_z(), note).position, glm::vec3(1, 2, 3));
    EXPECT_TRUE(note.empty());
    p.kind = app::LightDesc::Kind::Spot;
    EXPECT_EQ(app::light_from_file(p, quad_facing_z(), note).position, glm::vec3(1, 2, 3));
    EXPECT_NE(note.find("cone"), std::string::npos);
}

// Per vertex Phong under a directional light 60° off the normal: Ka + Kd cos 60° = 0.6, no highlight (the mirror
// ray is 60° from the eye; 0.5^128 is nothing), times the light colour on the diffuse part only.
TEST(FileLight, ShadesTheQuadAsThePhongFormulaSays) {
    app::Scene scene;
    scene.width = scene.height = 64;
    scene.model = quad_facing_z();
    app::LightDesc d;
    d.kind = app::LightDesc::Kind::Directional;
    d.color = raster::Color(1.0f, 0.5f, 1.0f);
    d.world_from_light = glm::rotate(glm::mat4(1.0f), glm::radians(60.0f), glm::vec3(0, 1, 0));
    scene.model.lights.push_back(d);
    scene.model.lights.push_back(d);
    const std::string warning = app::use_file_light(scene.model, scene.settings.light);
    EXPECT_NE(warning.find("1 more light(s) left out"), std::string::npos) << warning;
    scene.settings.shading = app::Shading::Gouraud;
    const app::Rgb8Image image = render(scene);
    const std::size_t centre = 3 * (32 * 64 + 32);
    EXPECT_NEAR(image.rgb[centre + 0], 255 * (0.2 + 0.8 * 0.5), 1.0);
    EXPECT_NEAR(image.rgb[centre + 1], 255 * (0.2 + 0.8 * 0.5 * 0.5), 1.0);
    EXPECT_NEAR(image.rgb[centre + 2], 255 * (0.2 + 0.8 * 0.5), 1.0);
}

}  // namespace
