// Cameras given as calibrated cameras give them: OpenCV intrinsics and camera-to-world poses. Known 3D points must
// land at the pixels the pinhole model puts them at, through the matrices and through a whole render.
#include "app/io/camera_poses.h"
#include "app/io/scene_json.h"
#include "app/render/renderer.h"
#include "app/scene/camera.h"
#include "app/scene/error.h"

#include <gtest/gtest.h>

#include <glm/ext/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

namespace {

constexpr int kW = 160, kH = 120;
const app::Intrinsics kK{110.0f, 95.0f, 72.3f, 55.6f};

// A pose that is no axis-aligned special case: turned about a tilted axis, away from the origin.
glm::mat4 tilted_pose() {
    glm::mat4 pose = glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f)));
    pose[3] = glm::vec4(0.4f, -0.3f, -2.5f, 1.0f);
    return pose;
}

// OpenCV's projection of a world point: into the camera's axes by the pose's inverse, then u = fx x / z + cx.
glm::vec2 opencv_pixel(const glm::vec3& world, const glm::mat4& pose) {
    const glm::vec3 c(glm::inverse(pose) * glm::vec4(world, 1.0f));
    return {kK.fx * c.x / c.z + kK.cx, kK.fy * c.y / c.z + kK.cy};
}

TEST(CalibratedCamera, PointsLandWhereThePinholeModelPutsThem) {
    app::CameraSettings camera;
    camera.intrinsics = kK;
    camera.near_plane = 0.05f;
    const glm::mat4 pose = tilted_pose();
    app::set_pose(camera, pose);
    const glm::mat4 clip_from_world = app::clip_from_view(camera, kW, kH) * app::view_from_world(camera);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), depth(0.5f, 20.0f);
    for (int i = 0; i < 200; ++i) {
        // A point in front of the camera, in its axes, then in the world's.
        const float z = depth(rng);
        const glm::vec3 world(pose * glm::vec4(0.6f * z * u(rng), 0.6f * z * u(rng), z, 1.0f));
        const glm::vec4 clip = clip_from_world * glm::vec4(world, 1.0f);
        // The viewport: window x from the left, y from the top; a pixel's centre is at its index plus a half.
        const float window_x = (clip.x / clip.w + 1.0f) * 0.5f * kW, window_y = (1.0f - clip.y / clip.w) * 0.5f * kH;
        const glm::vec2 want = opencv_pixel(world, pose);
        EXPECT_NEAR(window_x - 0.5f, want.x, 2e-3f) << i;
        EXPECT_NEAR(window_y - 0.5f, want.y, 2e-3f) << i;
    }
}

TEST(CalibratedCamera, ARenderCoversThePixelsOfKnownPoints) {
    // Small squares facing the camera around known points: each covers the pixel the point projects to, and leaves
    // the pixels 4 away uncovered.
    const glm::mat4 pose = tilted_pose();
    std::ostringstream pose_text, positions;
    pose_text.precision(9);
    positions.precision(9);
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) pose_text << (row + col > 0 ? ", " : "") << pose[col][row];
    const std::vector<glm::vec3> points{{0.1f, 0.2f, 3.0f}, {-0.8f, 0.5f, 4.0f}, {0.9f, -0.6f, 6.0f}};
    std::vector<glm::vec3> worlds;
    for (const glm::vec3& p : points) {
        const float h = 0.012f * p.z;  // about a pixel and a half either side
        const glm::vec3 corners[4] = {{p.x - h, p.y - h, p.z}, {p.x + h, p.y - h, p.z}, {p.x + h, p.y + h, p.z}, {p.x - h, p.y + h, p.z}};
        glm::vec3 world[4];
        for (int k = 0; k < 4; ++k) world[k] = glm::vec3(pose * glm::vec4(corners[k], 1.0f));
        // Two triangles, both windings, so culling keeps one of each pair.
        static constexpr int kTriangles[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};
        for (const auto& t : kTriangles)
            for (int k = 0; k < 3; ++k) {
                const glm::vec3& v = world[t[k]];
                positions << (positions.tellp() > 0 ? ", " : "") << "[" << v.x << ", " << v.y << ", " << v.z << "]";
            }
        worlds.push_back(glm::vec3(pose * glm::vec4(p, 1.0f)));
    }
    const std::string text = R"({"size": [160, 120], "background": [0, 0, 0], "shading": "unlit", "cull": "none",
        "meshes": [{"triangles": {"positions": [)" + positions.str() + R"(]}, "color": [1, 1, 1]}],
        "camera": {"pose": [)" + pose_text.str() + R"(]},
        "projection": {"intrinsics": [110, 95, 72.3, 55.6], "near": 0.05, "far": 50}})";
    const app::Scene scene = app::parse_scene(text, "points.json");
    ASSERT_EQ(scene.trajectory.size(), 1u);
    raster::Framebuffer frame;
    app::render_frame(scene, scene.camera, scene.settings, frame);
    for (const glm::vec3& world : worlds) {
        const glm::vec2 p = opencv_pixel(world, pose);
        const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
        ASSERT_TRUE(x >= 4 && y >= 4 && x < kW - 4 && y < kH - 4) << x << "," << y;
        EXPECT_EQ(frame.color(x, y).r, 255) << "the point projected to " << x << "," << y;
        EXPECT_EQ(frame.color(x + 4, y).r, 0) << x + 4 << "," << y;
        EXPECT_EQ(frame.color(x, y - 4).r, 0) << x << "," << y - 4;
    }
}

TEST(CalibratedCamera, BadIntrinsicsAndPosesAreRefusedWithTheReason) {
    EXPECT_THROW(app::parse_intrinsics("500,0,320,240", "--intrinsics"), app::UsageError);
    EXPECT_THROW(app::parse_intrinsics("500,500,320", "--intrinsics"), app::UsageError);
    EXPECT_THROW(app::parse_intrinsics("500,500,x,240", "--intrinsics"), app::UsageError);
    EXPECT_EQ(app::parse_intrinsics("500, 400, 319.5, 239.5", "--intrinsics").fy, 400.0f);
    const auto why = [](const std::string& text) {
        try {
            app::parse_pose(text, "--pose");
        } catch (const app::UsageError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(why("1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"), "accepted");
    EXPECT_EQ(why("1 0 0 5 0 1 0 6 0 0 1 7"), "accepted");  // 3x4
    EXPECT_NE(why("1.002 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1").find("axis 0 has length"), std::string::npos);
    EXPECT_EQ(why("1.0005 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"), "accepted");  // within 1e-3
    EXPECT_NE(why("-1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1").find("mirrors"), std::string::npos);
    EXPECT_NE(why("1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1").find("last row"), std::string::npos);
    EXPECT_NE(why("1 0 0 0 0 1 0 0 0 0 1 0 0 0 0").find("15 numbers"), std::string::npos);
    EXPECT_THROW(app::parse_scene(R"({"meshes": [], "projection": {"fov": 40, "intrinsics": [1, 1, 0, 0]}})", "s.json"), app::InputError);
    EXPECT_THROW(app::parse_scene(R"({"camera": {"pose": [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]}})", "s.json"), app::InputError);
    EXPECT_THROW(app::parse_scene(R"({"camera": {"orbit": [0, 0, 3], "pose": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]}})", "s.json"),
                 app::InputError);
}

}  // namespace
