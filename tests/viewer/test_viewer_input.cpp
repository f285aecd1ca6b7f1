// The viewer's pieces that need no window: mouse camera control, depth linearisation, input replay scripts, the map
// from window positions to frame pixels, the 2D and 3D triangle pickers, and the CPU-vs-GL frame comparison.
#include "app/scene/error.h"
#include "app/viewer/models/camera_control.h"
#include "app/viewer/models/frame_diff.h"
#include "app/viewer/models/frame_placement.h"
#include "app/viewer/models/mouse_camera.h"
#include "app/viewer/models/replay_player.h"
#include "app/viewer/models/replay_script.h"
#include "app/viewer/models/triangle_pick.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace app::viewer;

TEST(CameraControl, EyeFollowsTheOrbitConvention) {
    app::CameraSettings camera;  // az = el = 0: the eye on +Z
    camera.distance = 2.0f;
    const glm::vec3 eye = eye_position(camera);
    EXPECT_NEAR(eye.x, 0.0f, 1e-6f);
    EXPECT_NEAR(eye.y, 0.0f, 1e-6f);
    EXPECT_NEAR(eye.z, 2.0f, 1e-6f);
}

TEST(CameraControl, ElevationStopsShortOfThePoles) {
    app::CameraSettings camera;
    orbit(camera, 0.0f, 10000.0f);
    EXPECT_FLOAT_EQ(camera.elevation_deg, kMaxElevationDeg);
    // Still on the near side of the pole: the view direction never becomes parallel to +Y, so the image never flips.
    EXPECT_LT(eye_position(camera).y, camera.distance);
    EXPECT_GT(std::cos(glm::radians(camera.elevation_deg)), 0.0f);
    orbit(camera, 0.0f, -20000.0f);
    EXPECT_FLOAT_EQ(camera.elevation_deg, -kMaxElevationDeg);
}

TEST(CameraControl, DraggingRightTurnsTheEyeLeftAndAzimuthWraps) {
    app::CameraSettings camera;
    orbit(camera, 10.0f, 0.0f);
    EXPECT_FLOAT_EQ(camera.azimuth_deg, -10.0f * kOrbitDegPerPixel);
    EXPECT_LT(eye_position(camera).x, 0.0f);
    orbit(camera, -3000.0f, 0.0f);
    EXPECT_GT(camera.azimuth_deg, -180.0f);
    EXPECT_LE(camera.azimuth_deg, 180.0f);
}

TEST(CameraControl, LookAtCameraBecomesTheSameOrbit) {
    app::CameraSettings camera;
    camera.target = {1.0f, 0.0f, 0.0f};
    camera.look_at_eye = glm::vec3(1.0f, 2.0f, 2.0f);
    to_orbit(camera);
    EXPECT_FALSE(camera.look_at_eye.has_value());
    const glm::vec3 eye = eye_position(camera);
    EXPECT_NEAR(eye.x, 1.0f, 1e-5f);
    EXPECT_NEAR(eye.y, 2.0f, 1e-5f);
    EXPECT_NEAR(eye.z, 2.0f, 1e-5f);
}

TEST(CameraControl, PanMovesTheTargetInTheViewPlane) {
    app::CameraSettings camera;
    camera.distance = 3.0f;
    pan(camera, 100.0f, 0.0f, 720.0f);
    // Dragging right moves the scene right: the target goes to the camera's left (-X seen from +Z).
    EXPECT_LT(camera.target.x, 0.0f);
    EXPECT_NEAR(camera.target.y, 0.0f, 1e-6f);
    EXPECT_NEAR(camera.target.z, 0.0f, 1e-6f);
    // A point at the target's depth follows the cursor: 100 px of a 720 px view 2 d tan(30 deg) high.
    EXPECT_NEAR(-camera.target.x, 100.0f / 720.0f * 2.0f * 3.0f * std::tan(glm::radians(30.0f)), 1e-5f);
    const glm::vec3 before = camera.target;
    pan(camera, 0.0f, 50.0f, 720.0f);  // dragging down: the target goes up
    EXPECT_GT(camera.target.y, before.y);
}

TEST(CameraControl, ZoomScalesTheDistanceAndStaysPositive) {
    app::CameraSettings camera;
    camera.distance = 3.0f;
    zoom(camera, 1.0f);
    EXPECT_FLOAT_EQ(camera.distance, 3.0f * kZoomPerWheelStep);
    zoom(camera, 100000.0f);
    EXPECT_GE(camera.distance, kMinDistance);
}

TEST(CameraControl, FrameModelAimsAtTheBoundingBox) {
    app::Scene scene;
    app::Mesh mesh;
    mesh.positions = {{1, 1, 1}, {3, 1, 1}, {1, 3, 1}, {3, 3, 3}};
    scene.model.meshes.push_back(mesh);
    app::CameraSettings camera;
    ASSERT_TRUE(frame_model(camera, scene));
    EXPECT_NEAR(camera.target.x, 2.0f, 1e-6f);
    EXPECT_NEAR(camera.target.y, 2.0f, 1e-6f);
    EXPECT_NEAR(camera.target.z, 2.0f, 1e-6f);
    const float radius = std::sqrt(3.0f);
    EXPECT_GT(camera.distance * std::sin(glm::radians(camera.fov_deg / 2.0f)), radius);
    app::CameraSettings untouched;
    EXPECT_FALSE(frame_model(untouched, app::Scene{}));
}

TEST(CameraControl, DepthLinearisationInvertsTheProjection) {
    app::CameraSettings camera;
    camera.near_plane = 0.1f;
    camera.far_plane = 20.0f;
    EXPECT_NEAR(view_distance_from_depth(0.0f, camera), 0.1f, 1e-5f);
    EXPECT_NEAR(view_distance_from_depth(1.0f, camera), 20.0f, 1e-3f);
    const glm::mat4 clip_from_view = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 20.0f);
    for (const float distance : {0.5f, 1.5f, 7.0f}) {
        const glm::vec4 clip = clip_from_view * glm::vec4(0.0f, 0.0f, -distance, 1.0f);
        const float depth = 0.5f * clip.z / clip.w + 0.5f;
        EXPECT_NEAR(view_distance_from_depth(depth, camera), distance, 1e-3f * distance);
        EXPECT_NEAR(ndc_z_from_depth(depth), clip.z / clip.w, 1e-6f);
    }
}

TEST(ReplayScript, ParsesEveryCommandAndExpandsDrags) {
    const auto events = parse_replay("# a comment\n"
                                     "3 drag left 10 20 30 40 4\n"
                                     "1 move 5 6   # trailing comment\n"
                                     "2 key r\n"
                                     "2 scroll -1.5\n"
                                     "9 screenshot out.png\n"
                                     "9 resize 640 360\n"
                                     "10 iconify\n"
                                     "11 restore\n"
                                     "12 quit\n",
                                     "script");
    using Kind = ReplayEvent::Kind;
    ASSERT_EQ(events.size(), 8u + 7u);  // eight one-line events, and the drag's move, press, 4 moves and release
    EXPECT_EQ(events[0].kind, Kind::Move);
    EXPECT_EQ(events[0].frame, 1);
    EXPECT_EQ(events[1].kind, Kind::Key);
    EXPECT_EQ(events[1].key, "R");
    EXPECT_EQ(events[2].kind, Kind::Scroll);
    EXPECT_FLOAT_EQ(events[2].scroll, -1.5f);
    // drag at frame 3: move to the start, press one frame later, 4 moves, release.
    EXPECT_EQ(events[3].kind, Kind::Move);
    EXPECT_EQ(events[3].frame, 3);
    EXPECT_EQ(events[3].position, glm::vec2(10, 20));
    EXPECT_EQ(events[4].kind, Kind::Press);
    EXPECT_EQ(events[4].frame, 4);
    EXPECT_EQ(events[8].kind, Kind::Move);
    EXPECT_EQ(events[8].position, glm::vec2(30, 40));
    EXPECT_EQ(events[9].kind, Kind::Release);
    EXPECT_EQ(events[9].frame, 9);
    EXPECT_EQ(events[9].button, MouseButton::Left);
    EXPECT_EQ(events[10].kind, Kind::Screenshot);
    EXPECT_EQ(events[10].path, "out.png");
    EXPECT_EQ(events[11].kind, Kind::Resize);
    EXPECT_EQ(events[11].size, glm::ivec2(640, 360));
    EXPECT_EQ(events.back().kind, Kind::Quit);
    for (std::size_t i = 1; i < events.size(); ++i) EXPECT_LE(events[i - 1].frame, events[i].frame);
}

TEST(ReplayScript, DropNamesAFile) {
    const auto events = parse_replay("7 drop models/cube.obj\n", "script");
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].kind, ReplayEvent::Kind::Drop);
    EXPECT_EQ(events[0].frame, 7);
    EXPECT_EQ(events[0].path, "models/cube.obj");
}

TEST(ReplayScript, ErrorsNameTheFileAndLine) {
    auto message = [](const char* text) {
        try {
            parse_replay(text, "s.replay");
        } catch (const app::InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message("1 move 1 2\n2 jump\n").rfind("s.replay:2: unknown command 'jump'", 0), 0u) << message("1 move 1 2\n2 jump\n");
    EXPECT_NE(message("0 quit").find("s.replay:1: a frame number must be"), std::string::npos);
    EXPECT_NE(message("1 press thumb").find("unknown mouse button 'thumb'"), std::string::npos);
    EXPECT_NE(message("1 move 1").find("expected y"), std::string::npos);
    EXPECT_NE(message("1 quit now").find("unexpected 'now'"), std::string::npos);
    EXPECT_NE(message("1 key F13").find("unknown key 'F13'"), std::string::npos);
}

TEST(MouseCamera, ALeftDragOrbitsARightDragPansAndThePanelsKeepTheirPresses) {
    app::CameraSettings start;
    MouseCamera mouse;
    app::CameraSettings camera = start;
    EXPECT_FALSE(mouse.move({100, 100}, camera, 720.0f)) << "moving without a button moves nothing";
    mouse.button(0, true, /*ui_wants_mouse=*/false);
    EXPECT_TRUE(mouse.dragging());
    EXPECT_TRUE(mouse.move({140, 100}, camera, 720.0f));
    app::CameraSettings orbited = start;
    orbit(orbited, 40.0f, 0.0f);
    EXPECT_FLOAT_EQ(camera.azimuth_deg, orbited.azimuth_deg);
    EXPECT_EQ(camera.target, start.target);
    mouse.button(1, true, false);  // a second button does not take the drag over
    mouse.button(0, false, false);
    EXPECT_FALSE(mouse.dragging());

    camera = start;
    mouse.button(1, true, false);
    EXPECT_TRUE(mouse.move({140, 130}, camera, 720.0f));
    EXPECT_NE(camera.target, start.target) << "a right drag pans";
    EXPECT_FLOAT_EQ(camera.azimuth_deg, start.azimuth_deg);
    mouse.button(1, false, false);

    camera = start;
    mouse.button(0, true, /*ui_wants_mouse=*/true);  // a press on a panel
    EXPECT_FALSE(mouse.dragging());
    EXPECT_FALSE(mouse.move({300, 300}, camera, 720.0f));
    EXPECT_FALSE(mouse.scroll(1.0f, true, camera));
    EXPECT_TRUE(mouse.scroll(1.0f, false, camera));
    EXPECT_LT(camera.distance, start.distance) << "the wheel away from the user zooms in";
}

TEST(ReplayPlayer, HandsOutEachFramesEventsOnceAndKeepsTheReplayedMouse) {
    ReplayPlayer player(parse_replay("3 move 10 20\n3 press left\n5 scroll 2\n5 release left\n9 quit\n", "r.replay"));
    EXPECT_TRUE(player.take_due(2).empty());
    EXPECT_FALSE(player.mouse().position.has_value());
    EXPECT_EQ(player.take_due(3).size(), 2u);
    ASSERT_TRUE(player.mouse().position.has_value());
    EXPECT_EQ(*player.mouse().position, glm::vec2(10, 20));
    EXPECT_TRUE(player.mouse().down[0]);
    EXPECT_TRUE(player.take_due(4).empty());
    EXPECT_EQ(player.take_due(6).size(), 2u) << "frame 5's events, taken late, still come";
    EXPECT_FALSE(player.mouse().down[0]);
    EXPECT_FLOAT_EQ(player.take_wheel(), 2.0f);
    EXPECT_FLOAT_EQ(player.take_wheel(), 0.0f);
    EXPECT_FALSE(player.done());
    const auto last = player.take_due(9);
    ASSERT_EQ(last.size(), 1u);
    EXPECT_EQ(last[0].kind, ReplayEvent::Kind::Quit);
    EXPECT_TRUE(player.done());
}

TEST(FramePlacement, TwoDCanvasFitsAtAWholeZoom) {
    const FramePlacement p = fit_frame({160, 100}, {1280.0f, 720.0f});
    EXPECT_EQ(p.size, glm::vec2(1120.0f, 700.0f));  // zoom 7
    EXPECT_EQ(p.origin, glm::vec2(80.0f, 10.0f));
    EXPECT_EQ(p.pixel_at({80.0f, 10.0f}), glm::ivec2(0, 0));
    EXPECT_EQ(p.pixel_at({80.0f + 7.0f * 159.5f, 10.0f + 7.0f * 99.5f}), glm::ivec2(159, 99));
    EXPECT_FALSE(p.pixel_at({79.0f, 300.0f}).has_value());
    EXPECT_FALSE(p.pixel_at({1201.0f, 300.0f}).has_value());
    EXPECT_EQ(p.to_window({1.0f, 1.0f}), glm::vec2(87.0f, 17.0f));
    // Larger than the window: shrunk to fit.
    const FramePlacement big = fit_frame({2560, 1440}, {1280.0f, 720.0f});
    EXPECT_EQ(big.size, glm::vec2(1280.0f, 720.0f));
    EXPECT_EQ(big.pixel_at({1279.9f, 719.9f}), glm::ivec2(2559, 1439));
    // A minimised window: nothing is under the cursor.
    EXPECT_FALSE(fit_frame({160, 100}, {0.0f, 0.0f}).pixel_at({0.0f, 0.0f}).has_value());
}

// A fitted 2D frame sits beside a panel that stands along the window's side, not under it; a short floating panel
// (the stats) does not move it, and panels that leave too little room give the whole window back.
TEST(FramePlacement, FitBesideTheColumnPanels) {
    const PanelRect settings{{8.0f, 8.0f}, {368.0f, 712.0f}}, stats{{952.0f, 8.0f}, {1272.0f, 200.0f}};
    const PanelRect panels[] = {settings, stats};
    const FramePlacement p = fit_frame_beside({160, 100}, {1280.0f, 720.0f}, panels, 2);
    EXPECT_EQ(p.size, glm::vec2(800.0f, 500.0f));  // zoom 5: floor(min(912 / 160, 720 / 100))
    EXPECT_EQ(p.origin, glm::vec2(368.0f + 56.0f, 110.0f));
    EXPECT_FALSE(p.pixel_at({300.0f, 360.0f}).has_value()) << "no frame pixel under the panel";
    const FramePlacement folded = fit_frame_beside({160, 100}, {1280.0f, 720.0f}, &stats, 1);
    EXPECT_EQ(folded.origin, fit_frame({160, 100}, {1280.0f, 720.0f}).origin) << "the panel folded: the whole window";
    const PanelRect wide{{0.0f, 0.0f}, {1100.0f, 720.0f}};
    EXPECT_EQ(fit_frame_beside({160, 100}, {1280.0f, 720.0f}, &wide, 1).origin, fit_frame({160, 100}, {1280.0f, 720.0f}).origin);
    const PanelRect right_column{{900.0f, 0.0f}, {1280.0f, 720.0f}};
    const FramePlacement r = fit_frame_beside({160, 100}, {1280.0f, 720.0f}, &right_column, 1);
    EXPECT_LE(r.origin.x + r.size.x, 900.0f);
}

TEST(FramePlacement, ScaledFrameFillsTheWindow) {
    const FramePlacement p = fill_window({640, 360}, {1280.0f, 720.0f});
    EXPECT_EQ(p.pixel_at({1279.0f, 719.0f}), glm::ivec2(639, 359));
    EXPECT_EQ(p.pixel_at({2.5f, 3.5f}), glm::ivec2(1, 1));
}

TEST(TrianglePick, FindsTheLastDrawnTriangleUnderThePixel) {
    app::Scene scene;
    const std::array<raster::Color, 3> red{raster::Color{1, 0, 0}, raster::Color{1, 0, 0}, raster::Color{1, 0, 0}};
    const std::array<raster::Color, 3> blue{raster::Color{0, 0, 1}, raster::Color{0, 0, 1}, raster::Color{0, 0, 1}};
    scene.draws.push_back(app::TriangleDraw{{glm::ivec2{0, 0}, {20, 0}, {0, 20}}, red, {}, {}});
    scene.draws.push_back(app::LineDraw{{0, 0}, {5, 5}, {}, {}, {}});
    scene.draws.push_back(app::TriangleDraw{{glm::ivec2{5, 5}, {15, 5}, {5, 15}}, blue, {}, {}});
    const auto on_top = pick_2d_triangle(scene, {6, 6});
    ASSERT_TRUE(on_top.has_value());
    EXPECT_EQ(on_top->label, "draw[2] triangle");
    EXPECT_EQ(on_top->c[0], raster::Color(0, 0, 1));
    const auto below = pick_2d_triangle(scene, {1, 1});
    ASSERT_TRUE(below.has_value());
    EXPECT_EQ(below->label, "draw[0] triangle");
    EXPECT_FALSE(pick_2d_triangle(scene, {19, 19}).has_value());
    EXPECT_FALSE(pick_2d_triangle(scene, {-1, 3}).has_value());
}

// Two squares facing the camera (on +Z looking at the origin), a red one at z = 0 and a blue one nearer at z = 0.5
// covering only the right half of the view; each square is two counter-clockwise triangles.
app::Scene two_square_scene() {
    app::Scene scene;
    auto square = [](float x0, float x1, float z, glm::vec3 color) {
        app::Mesh mesh;
        mesh.positions = {{x0, -1.0f, z}, {x1, -1.0f, z}, {x1, 1.0f, z}, {x0, 1.0f, z}};
        mesh.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
        mesh.colors.assign(4, color);
        mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
        return mesh;
    };
    scene.model.meshes.push_back(square(-1.0f, 1.0f, 0.0f, {1, 0, 0}));
    scene.model.meshes.push_back(square(0.0f, 1.0f, 0.5f, {0, 0, 1}));
    scene.camera.distance = 3.0f;
    return scene;
}

TEST(TrianglePick, FindsTheFrontMost3DTriangleUnderThePixel) {
    const app::Scene scene = two_square_scene();
    const glm::ivec2 frame{200, 200};
    const auto left = pick_3d_triangle(scene, scene.camera, scene.settings, frame, {60, 100});
    ASSERT_TRUE(left.has_value());
    EXPECT_EQ(left->label.rfind("mesh[0] triangle[", 0), 0u) << left->label;
    EXPECT_EQ(left->c[0], raster::Color(1, 0, 0));
    ASSERT_TRUE(left->has_depth);
    const auto right = pick_3d_triangle(scene, scene.camera, scene.settings, frame, {150, 100});
    ASSERT_TRUE(right.has_value());
    EXPECT_EQ(right->label.rfind("mesh[1] triangle[", 0), 0u) << right->label;  // nearer, so in front
    EXPECT_EQ(right->c[0], raster::Color(0, 0, 1));
    EXPECT_LT(right->depth[0], left->depth[0]);
    // Vertices truncated to pixels as the scanline rasterizer does: the blue square's left edge is x = 0, the centre.
    for (const glm::ivec2& p : right->p) EXPECT_TRUE(p.x == 100 || p.x > 150) << p.x;
    EXPECT_FALSE(pick_3d_triangle(scene, scene.camera, scene.settings, frame, {2, 2}).has_value());
    // Seen from behind, every face is a back face: culled, nothing is picked; without culling the red one is.
    app::CameraSettings behind = scene.camera;
    behind.azimuth_deg = 180.0f;
    EXPECT_FALSE(pick_3d_triangle(scene, behind, scene.settings, frame, {100, 100}).has_value());
    app::RenderSettings no_cull = scene.settings;
    no_cull.cull_back = false;
    const auto from_behind = pick_3d_triangle(scene, behind, no_cull, frame, {60, 100});
    ASSERT_TRUE(from_behind.has_value());
    // The default picker prefers the 3D pick and falls back to 2D triangles.
    EXPECT_EQ(pick_triangle(scene, scene.camera, scene.settings, frame, {150, 100})->label, right->label);
}

TEST(FrameDiff, CountsDifferencesAndComputesPsnr) {
    raster::Image<raster::Rgba8> cpu(4, 2, raster::Rgba8{10, 20, 30, 255}), gl = cpu;
    raster::Image<raster::Rgba8> heat;
    const FrameDiff same = compare_frames(cpu, gl, nullptr, nullptr, &heat);
    EXPECT_TRUE(same.valid);
    EXPECT_EQ(same.max_diff, 0);
    EXPECT_EQ(same.differing, 0);
    EXPECT_TRUE(std::isinf(same.psnr_db));
    EXPECT_EQ(same.coverage_mismatch, -1);
    EXPECT_EQ(heat(3, 1), (raster::Rgba8{0, 0, 0, 255}));
    gl(1, 0).g = 21;   // one step
    gl(2, 1).b = 130;  // a hundred steps
    raster::Image<float> depth_a(4, 2, 0.5f), depth_b = depth_a;
    depth_b(0, 0) = 1.0f;
    const FrameDiff d = compare_frames(cpu, gl, &depth_a, &depth_b, &heat);
    EXPECT_EQ(d.max_diff, 100);
    EXPECT_EQ(d.differing, 2);
    EXPECT_EQ(d.beyond_one, 1);
    EXPECT_EQ(d.coverage_mismatch, 1);
    const double rmse = std::sqrt((1.0 + 100.0 * 100.0) / 24.0);
    EXPECT_NEAR(d.rmse, rmse, 1e-9);
    EXPECT_NEAR(d.psnr_db, 20.0 * std::log10(255.0 / rmse), 1e-9);
    EXPECT_EQ(heat(1, 0), diff_color(1));
    EXPECT_NE(heat(1, 0), (raster::Rgba8{0, 0, 0, 255}));  // one step still shows on black
    EXPECT_EQ(heat(2, 1), diff_color(100));
    EXPECT_EQ(diff_color(255), (raster::Rgba8{255, 0, 0, 255}));
    // Frames of different sizes are not compared.
    EXPECT_FALSE(compare_frames(cpu, raster::Image<raster::Rgba8>(2, 2), nullptr, nullptr, nullptr).valid);
}

TEST(OverdrawHeat, EachCountGetsItsOwnColourAndZeroStaysBlack) {
    raster::Image<raster::Rgba8> counts(5, 1), heat;
    const std::uint8_t c[] = {0, 1, 2, 4, 200};
    for (int x = 0; x < 5; ++x) counts(x, 0) = {c[x], 0, 0, 255};
    overdraw_heat(counts, heat);
    ASSERT_EQ(heat.width(), 5);
    EXPECT_EQ(heat(0, 0), (raster::Rgba8{0, 0, 0, 255}));
    for (int x = 1; x < 5; ++x) {
        EXPECT_EQ(heat(x, 0), diff_color(std::min(255, 32 * c[x])));
        EXPECT_NE(heat(x, 0), heat(x - 1, 0));
    }
    EXPECT_EQ(heat(4, 0), (raster::Rgba8{255, 0, 0, 255}));
}

}  // namespace
