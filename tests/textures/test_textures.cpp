// Textures through the whole pipeline: exact texels at pixel centres, perspective-correct uv against the analytic
// ray-plane hit, mip selection far away, wrap modes, sRGB, the texture cache; the --texture and --filter options
// through the binary; the handout's dino and plane (from ../shared) and the glTF texture models against goldens
// (RENDU_UPDATE_GOLDEN=1 rewrites them; look at them before committing).
#include "app/io/image_io.h"
#include "app/io/model_loader.h"
#include "app/io/scene_json.h"
#include "app/render/renderer.h"
#include "app/scene/error.h"
#include "app/scene/mesh_bounds.h"
#include "app/scene/model_textures.h"
#include "app/scene/texture_cache.h"

#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;
using app::RasterizerKind;

const raster::Rgba8 kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255}, kBlue{0, 0, 255, 255}, kWhite{255, 255, 255, 255};

fs::path output_dir() {
    const fs::path dir(RENDU_TEST_OUTPUT_DIR);
    fs::create_directories(dir);
    return dir;
}

std::array<int, 3> pixel(const app::Rgb8Image& image, int x, int y) {
    const std::size_t i = static_cast<std::size_t>(3 * (x + image.width * y));
    return {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}
std::array<int, 3> rgb(raster::Rgba8 c) { return {c.r, c.g, c.b}; }

app::Rgb8Image render(const app::Scene& scene) {
    raster::Framebuffer frame;
    app::render_frame(scene, scene.camera, scene.settings, frame);
    return app::to_rgb8(frame.color);
}

// 2 x 2 texture, stored top row first: red green / blue white. So uv (0, 0), the bottom left, is blue.
app::TextureImage two_by_two() {
    app::TextureImage t;
    t.source = "2x2";
    t.srgb = false;
    t.texels = raster::Image<raster::Rgba8>(2, 2);
    t.texels(0, 0) = kRed;
    t.texels(1, 0) = kGreen;
    t.texels(0, 1) = kBlue;
    t.texels(1, 1) = kWhite;
    return t;
}

// A quad on z = 0 from (-1, -1) to (1, 1) with uvs uv_lo..uv_hi, seen by an orthographic camera that fits it to the
// image: pixel centre (x + 0.5, y + 0.5) has u = lo + (hi - lo) (x + 0.5) / W exactly (up to rounding).
app::Scene quad_scene(int size, app::TextureImage texture, glm::vec2 uv_lo, glm::vec2 uv_hi, app::Filter filter,
                      app::Wrap wrap = app::Wrap::Repeat) {
    app::Scene scene;
    scene.width = scene.height = size;
    app::Mesh mesh;
    mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    mesh.normals.assign(4, {0, 0, 1});
    mesh.uvs = {uv_lo, {uv_hi.x, uv_lo.y}, uv_hi, {uv_lo.x, uv_hi.y}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh.material = 0;
    app::Material material;
    material.base_color_texture = 0;
    material.filter = filter;
    material.wrap_s = material.wrap_t = wrap;
    scene.model.meshes.push_back(mesh);
    scene.model.materials.push_back(material);
    scene.model.textures.push_back(std::move(texture));
    scene.camera.perspective = false;
    scene.camera.ortho_height = 2.0f;
    scene.settings.shading = app::Shading::Unlit;
    return scene;
}

TEST(TexturePipeline, NearestGivesTheExactTexelAtEveryPixelCentre) {
    for (RasterizerKind r : {RasterizerKind::Halfspace, RasterizerKind::Scanline}) {
        app::Scene scene = quad_scene(8, two_by_two(), {0, 0}, {1, 1}, app::Filter::Nearest);
        scene.settings.rasterizer = r;
        const app::Rgb8Image image = render(scene);
        // The scanline rasterizer's vertices land on pixel corners by truncation: its uv is off by up to a pixel, so
        // only the quadrants' inner pixels are checked there.
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                if (r == RasterizerKind::Scanline && (x == 0 || x == 3 || x == 4 || x == 7 || y == 0 || y == 3 || y == 4 || y == 7))
                    continue;
                const raster::Rgba8 want = y < 4 ? (x < 4 ? kRed : kGreen) : (x < 4 ? kBlue : kWhite);
                EXPECT_EQ(pixel(image, x, y), rgb(want)) << "pixel " << x << "," << y << (r == RasterizerKind::Scanline ? " scanline" : "");
            }
    }
}

TEST(TexturePipeline, BilinearBlendsTheTexelsAsTheHandoutSays) {
    // 2 x 2 pixels on a 2 x 2 texture: pixel centres sit on texel centres, so bilinear returns the texels unblended;
    // at 4 x 4 the inner pixel centres sit 1/4 texel from the centre lines: 3/4 of one texel, 1/4 of the other.
    app::Scene scene = quad_scene(4, two_by_two(), {0, 0}, {1, 1}, app::Filter::Bilinear, app::Wrap::ClampToEdge);
    const app::Rgb8Image image = render(scene);
    EXPECT_EQ(pixel(image, 0, 0), rgb(kRed));
    EXPECT_EQ(pixel(image, 3, 3), rgb(kWhite));
    // Pixel (1, 0): u = 3/8 -> 3/4 red + 1/4 green at the top row (v = 7/8, clamped onto the top row).
    EXPECT_EQ(pixel(image, 1, 0), (std::array<int, 3>{191, 64, 0}));
}

// The wrap rules of GL for a coordinate in texel units (t = u * size - 0.5 for the texel centres), nearest.
int wrapped_texel(float u, int size, app::Wrap wrap) {
    const int i = static_cast<int>(std::floor(u * static_cast<float>(size)));
    switch (wrap) {
        case app::Wrap::Repeat: return ((i % size) + size) % size;
        case app::Wrap::ClampToEdge: return std::clamp(i, 0, size - 1);
        case app::Wrap::MirroredRepeat: {
            const int period = ((i % (2 * size)) + 2 * size) % (2 * size);
            return period < size ? period : 2 * size - 1 - period;
        }
    }
    return 0;
}

TEST(TexturePipeline, WrapModesThroughThePipeline) {
    for (app::Wrap wrap : {app::Wrap::Repeat, app::Wrap::ClampToEdge, app::Wrap::MirroredRepeat}) {
        const int n = 12;
        app::Scene scene = quad_scene(n, two_by_two(), {-1, -1}, {2, 2}, app::Filter::Nearest, wrap);
        const app::Rgb8Image image = render(scene);
        const app::TextureImage tex = two_by_two();
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const float u = -1.0f + 3.0f * (static_cast<float>(x) + 0.5f) / n;
                const float v = 2.0f - 3.0f * (static_cast<float>(y) + 0.5f) / n;
                const int tx = wrapped_texel(u, 2, wrap);
                const int ty = 1 - wrapped_texel(v, 2, wrap);  // v = 0 is the bottom row: storage row 1
                EXPECT_EQ(pixel(image, x, y), rgb(tex.texels(tx, ty))) << "wrap " << static_cast<int>(wrap) << " pixel " << x << "," << y;
            }
    }
}

// A floor y = -1 from z = -0.5 to -16.5, x in [-4, 4], under a camera at the origin looking down -Z; u = (x + 4) / 8,
// v = (z + 16.5) / 16, an 8 x 8 checker. Each pixel centre's ray meets the floor at an analytic uv; the cell there
// must be the pixel's colour, except within 1% of a cell edge.
struct FloorCheck {
    int checked = 0, wrong = 0;
};

FloorCheck check_floor(bool perspective_correct, RasterizerKind r) {
    const int w = 96, h = 96;
    app::Scene scene;
    scene.width = w;
    scene.height = h;
    app::Mesh mesh;
    mesh.positions = {{-4, -1, -0.5f}, {4, -1, -0.5f}, {4, -1, -16.5f}, {-4, -1, -16.5f}};
    mesh.normals.assign(4, {0, 1, 0});
    mesh.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh.material = 0;
    app::Material material;
    material.base_color_texture = 0;
    material.filter = app::Filter::Nearest;
    scene.model.meshes.push_back(mesh);
    scene.model.materials.push_back(material);
    scene.model.textures.push_back(app::make_checker_image(8, 64, raster::Color(1.0f), raster::Color(0.0f)));
    scene.camera.look_at_eye = glm::vec3(0.0f);
    scene.camera.target = {0, 0, -1};
    scene.camera.fov_deg = 60.0f;
    scene.camera.near_plane = 0.1f;
    scene.camera.far_plane = 100.0f;
    scene.settings.shading = app::Shading::Unlit;
    scene.settings.interpolation = perspective_correct ? app::Interpolation::PerspectiveCorrect : app::Interpolation::Affine;
    scene.settings.rasterizer = r;
    const app::Rgb8Image image = render(scene);
    const float t = std::tan(glm::radians(30.0f));
    FloorCheck result;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float dx = (2.0f * (static_cast<float>(x) + 0.5f) / w - 1.0f) * t;
            const float dy = (1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / h) * t;
            if (dy >= 0.0f) continue;
            const float s = -1.0f / dy;  // the ray (dx, dy, -1) s meets y = -1
            const float px = s * dx, pz = -s;
            if (px < -3.9f || px > 3.9f || pz > -0.6f || pz < -16.4f) continue;
            const float cu = (px + 4.0f) / 8.0f * 8.0f, cv = (pz + 16.5f) / 16.0f * 8.0f;  // in cells
            const float eu = std::abs(cu - std::round(cu)), ev = std::abs(cv - std::round(cv));
            if (eu < 0.01f || ev < 0.01f) continue;
            const int cx = static_cast<int>(cu), cy = 7 - static_cast<int>(cv);  // storage row: v = 0 at the bottom
            const int want = (cx + cy) % 2 == 0 ? 255 : 0;
            ++result.checked;
            if (pixel(image, x, y)[0] != want) ++result.wrong;
        }
    return result;
}

TEST(TexturePipeline, PerspectiveCorrectUvMatchesTheAnalyticFloor) {
    const FloorCheck good = check_floor(true, RasterizerKind::Halfspace);
    EXPECT_GT(good.checked, 2000);
    EXPECT_EQ(good.wrong, 0);
    // Screen-space (affine) uv, the handout's, bends the checker: the same check sees it.
    const FloorCheck affine = check_floor(false, RasterizerKind::Halfspace);
    EXPECT_GT(affine.wrong, affine.checked / 10);
}

TEST(TexturePipeline, ScanlinePerspectiveCorrectUvIsCloseToTheAnalyticFloor) {
    // The classic rasterizer places vertices by truncation, so the floor shifts by up to a pixel: a few misses.
    const FloorCheck good = check_floor(true, RasterizerKind::Scanline);
    EXPECT_GT(good.checked, 2000);
    EXPECT_LT(good.wrong, good.checked / 20);
}

// A fine black and white checker (2 texels a cell) on a small, distant quad: about 12 texels a pixel.
app::Scene far_checker(app::Filter filter) {
    app::Scene scene = quad_scene(64, app::make_checker_image(128, 256, raster::Color(1.0f), raster::Color(0.0f)), {0, 0}, {1, 1}, filter);
    scene.camera.perspective = true;
    scene.camera.look_at_eye = glm::vec3(0.0f, 0.0f, 10.0f);
    scene.settings.override_filter = false;
    return scene;
}

// Mean absolute distance from mid grey over the quad's inner pixels.
double grey_deviation(const app::Rgb8Image& image, double grey) {
    double sum = 0.0;
    int n = 0;
    for (int y = 26; y < 38; ++y)
        for (int x = 26; x < 38; ++x) {
            sum += std::abs(pixel(image, x, y)[0] - grey);
            ++n;
        }
    return sum / n;
}

TEST(TexturePipeline, TrilinearPicksACoarserMipFarAway) {
    const app::Rgb8Image tri = render(far_checker(app::Filter::Trilinear));
    const app::Rgb8Image nearest = render(far_checker(app::Filter::Nearest));
    EXPECT_LT(grey_deviation(tri, 127.5), 2.0);       // the mip levels average the cells to 0.5
    EXPECT_GT(grey_deviation(nearest, 127.5), 100.0);  // level 0 gives black or white
    // --filter replaces the material's own.
    app::Scene overridden = far_checker(app::Filter::Nearest);
    overridden.settings.filter = app::Filter::Trilinear;
    overridden.settings.override_filter = true;
    EXPECT_LT(grey_deviation(render(overridden), 127.5), 2.0);
}

TEST(TexturePipeline, SrgbEncodesTheLinearAverage) {
    app::Scene scene = far_checker(app::Filter::Trilinear);
    scene.settings.srgb = true;
    // Linear 0.5 is sRGB 0.735: byte 188.
    EXPECT_LT(grey_deviation(render(scene), 188.0), 2.0);
    // An sRGB texture is decoded: byte 188 in the texture is linear 0.5 out with srgb on, and stays 188 with it off.
    app::TextureImage grey;
    grey.source = "grey";
    grey.srgb = true;
    grey.texels = raster::Image<raster::Rgba8>(2, 2, raster::Rgba8{188, 188, 188, 255});
    app::Scene plain = quad_scene(4, grey, {0, 0}, {1, 1}, app::Filter::Nearest);
    EXPECT_EQ(pixel(render(plain), 1, 1), (std::array<int, 3>{188, 188, 188}));
    plain.settings.srgb = true;  // decoded then encoded again: the same byte
    EXPECT_EQ(pixel(render(plain), 1, 1), (std::array<int, 3>{188, 188, 188}));
}

TEST(TexturePipeline, TexturesAreBuiltOncePerModel) {
    app::Scene scene = quad_scene(16, two_by_two(), {0, 0}, {1, 1}, app::Filter::Trilinear);
    for (int i = 0; i < 3; ++i) render(scene);
    EXPECT_EQ(scene.textures->builds(), 1u);
    // A copy of the scene holds the same texels under the same version: it shares the texture.
    const app::Scene copy = scene;
    render(copy);
    render(copy);
    EXPECT_EQ(scene.textures->builds(), 1u);
    scene.model.textures[0].srgb = true;
    scene.settings.srgb = true;  // another decoding is another texture
    render(scene);
    EXPECT_EQ(scene.textures->builds(), 2u);
    // An edit in place that says so is drawn at once; the copy keeps its own texels and its texture.
    scene.model.textures[0].texels(0, 0) = raster::Rgba8{1, 2, 3, 255};
    scene.model.textures[0].changed();
    render(scene);
    EXPECT_EQ(scene.textures->builds(), 3u);
    render(copy);
    EXPECT_EQ(scene.textures->builds(), 3u);
}

TEST(TexturePipeline, ANewImageAtAFreedImagesAddressGetsItsOwnTexture) {
    // The cache once keyed on the texel storage's address and a sample of 64 texels: an image allocated where a freed
    // one was, of the same size and sample, got the freed one's texture. Versions never repeat.
    app::TextureCache cache;
    std::uint64_t first_version = 0;
    const void* first_address = nullptr;
    {
        app::TextureImage a;
        a.texels = raster::Image<raster::Rgba8>(64, 64, raster::Rgba8{10, 10, 10, 255});
        first_version = a.version;
        first_address = a.texels.data();
        cache.get(a, raster::TexelEncoding::Linear);
    }
    app::TextureImage b;
    b.texels = raster::Image<raster::Rgba8>(64, 64, raster::Rgba8{10, 10, 10, 255});
    b.texels(1, 1) = raster::Rgba8{200, 0, 0, 255};  // off the old sample grid
    EXPECT_NE(b.version, first_version);
    cache.get(b, raster::TexelEncoding::Linear);
    EXPECT_EQ(cache.builds(), 2u) << (b.texels.data() == first_address ? "same address reused" : "new address");
}

TEST(TexturePipeline, EveryShadingSamplesTheTexture) {
    // A white-lit quad facing the headlight: each shading shows the four texel colours in the four quadrants.
    for (app::Shading s : {app::Shading::Unlit, app::Shading::Flat, app::Shading::Gouraud, app::Shading::Phong, app::Shading::Blinn}) {
        app::Scene scene = quad_scene(16, two_by_two(), {0, 0}, {1, 1}, app::Filter::Nearest);
        scene.camera.perspective = true;
        scene.camera.look_at_eye = glm::vec3(0.0f, 0.0f, 1.8f);
        scene.settings.shading = s;
        scene.settings.phong.ks = 0.0f;
        const app::Rgb8Image image = render(scene);
        const auto red = pixel(image, 4, 4), green = pixel(image, 11, 4), blue = pixel(image, 4, 11), white = pixel(image, 11, 11);
        EXPECT_GT(red[0], 150) << static_cast<int>(s);
        EXPECT_EQ(red[1], 0);
        EXPECT_EQ(green[0], 0);
        EXPECT_GT(green[1], 150);
        EXPECT_GT(blue[2], 150);
        EXPECT_EQ(blue[0], 0);
        EXPECT_GT(white[0], 150);
        EXPECT_EQ(white[0], white[1]);
    }
}

// [SECTION] Through the binary

struct CliRun {
    int status;
    std::string err;
};

// Runs rendu with `args`, in an environment without RENDU_DATA but for the assignments in `env`.
CliRun run_rendu(const std::string& args, const std::string& env = "") {
    // One file per test: ctest runs the tests of this file as parallel processes.
    const fs::path err = output_dir() / (std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) + ".stderr.txt");
    const std::string command = "env -u RENDU_DATA " + env + " '" + RENDU_BIN + "' " + args + " 2> '" + err.string() + "'";
    const int raw = std::system(command.c_str());
    std::ifstream in(err);
    std::stringstream text;
    text << in.rdbuf();
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text.str()};
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

const char* kQuadObj = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";

TEST(TextureCli, TextureOnABareObj) {
    const fs::path dir = output_dir();
    write_text(dir / "quad.obj", kQuadObj);
    app::Rgb8Image tex{2, 2, {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255}};
    app::write_image(dir / "tex.ppm", tex);
    const fs::path out = dir / "quad_textured.png";
    const CliRun r = run_rendu("'" + (dir / "quad.obj").string() + "' --texture '" + (dir / "tex.ppm").string() +
                            "' --shading unlit --filter nearest --size 32x32 --camera 0,0,1.2 -q --frames 1 --out '" + out.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const app::Rgb8Image image = app::read_image(out);
    EXPECT_EQ(pixel(image, 12, 12), (std::array<int, 3>{255, 0, 0}));
    EXPECT_EQ(pixel(image, 19, 12), (std::array<int, 3>{0, 255, 0}));
    EXPECT_EQ(pixel(image, 12, 19), (std::array<int, 3>{0, 0, 255}));
    EXPECT_EQ(pixel(image, 19, 19), (std::array<int, 3>{255, 255, 255}));
}

bool one_line_naming(const std::string& err, const std::string& name) {
    return err.find(name) != std::string::npos && err.find('\n') == err.size() - 1;
}

TEST(TextureCli, BadTextureFileIsOneLineNamingIt) {
    const fs::path dir = output_dir();
    write_text(dir / "quad.obj", kQuadObj);
    write_text(dir / "garbage.png", "this is not an image");
    const CliRun r = run_rendu("'" + (dir / "quad.obj").string() + "' --texture '" + (dir / "garbage.png").string() + "' -q --frames 1 --out '" +
                            (dir / "never.png").string() + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(one_line_naming(r.err, "garbage.png")) << r.err;
    const CliRun missing = run_rendu("'" + (dir / "quad.obj").string() + "' --texture '" + (dir / "absent.ppm").string() + "' -q --frames 1 --out '" +
                                  (dir / "never.png").string() + "'");
    EXPECT_EQ(missing.status, 1);
    EXPECT_TRUE(one_line_naming(missing.err, "absent.ppm")) << missing.err;
}

TEST(TextureCli, TextureOnAMeshWithoutUvsNamesTheModel) {
    const fs::path dir = output_dir();
    write_text(dir / "bare.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nf 1 2 3\n");
    app::write_image(dir / "tex.ppm", app::Rgb8Image{1, 1, {9, 9, 9}});
    const CliRun r = run_rendu("'" + (dir / "bare.obj").string() + "' --texture '" + (dir / "tex.ppm").string() + "' -q --frames 1 --out '" +
                            (dir / "never.png").string() + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(one_line_naming(r.err, "bare.obj")) << r.err;
}

TEST(TextureCli, SceneTextureErrorsNameTheFile) {
    const fs::path dir = output_dir();
    write_text(dir / "bad_texture.json", R"({"meshes": [{"builtin": "plane", "texture": "nowhere.ppm"}]})");
    const CliRun r = run_rendu("'" + (dir / "bad_texture.json").string() + "' -q --frames 1 --out '" + (dir / "never.png").string() + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(one_line_naming(r.err, "nowhere.ppm")) << r.err;
    write_text(dir / "bad_filter.json", R"({"meshes": [{"builtin": "plane"}], "filter": "cubic"})");
    const CliRun f = run_rendu("'" + (dir / "bad_filter.json").string() + "' -q --frames 1 --out '" + (dir / "never.png").string() + "'");
    EXPECT_EQ(f.status, 1);
    EXPECT_TRUE(one_line_naming(f.err, "bad_filter.json")) << f.err;
}

// Every file of the corpus's bad/ folder through the binary: what the loader rejects exits 1 with one line naming
// the file and leaves no image, for one frame and for a folder of frames; what it accepts renders.
TEST(BadModelCli, EveryBadFileFailsOnOneLineOrRenders) {
    const fs::path bad = fs::path(RENDU_SHARED_DIR) / "models" / "bad";
    if (!fs::is_directory(bad)) GTEST_SKIP() << bad << " not found";
    const fs::path dir = output_dir() / "bad_cli";
    fs::create_directories(dir);
    int rejected = 0, rendered = 0;
    for (const auto& e : fs::directory_iterator(bad)) {
        const std::string ext = e.path().extension().string();
        if (ext != ".obj" && ext != ".gltf" && ext != ".glb") continue;
        SCOPED_TRACE(e.path().filename().string());
        bool loads = true;
        try {
            app::load_model(e.path());
        } catch (const app::InputError&) {
            loads = false;
        }
        const fs::path out = dir / (e.path().filename().string() + ".png"), frames = dir / (e.path().filename().string() + "_frames");
        fs::remove(out);
        fs::remove_all(frames);
        const CliRun one = run_rendu("-q --frames 1 --out '" + out.string() + "' '" + e.path().string() + "'");
        if (loads) {
            ++rendered;
            EXPECT_EQ(one.status, 0) << one.err;
            EXPECT_TRUE(fs::exists(out));
            continue;
        }
        ++rejected;
        EXPECT_EQ(one.status, 1);
        EXPECT_TRUE(one_line_naming(one.err, e.path().filename().string())) << one.err;
        EXPECT_FALSE(fs::exists(out));
        const CliRun many = run_rendu("-q --frames 3 --out '" + frames.string() + "' '" + e.path().string() + "'");
        EXPECT_EQ(many.status, 1);
        EXPECT_FALSE(fs::exists(frames));
    }
    EXPECT_GE(rejected, 20);
    EXPECT_GE(rendered, 5);
}

// [SECTION] Goldens

bool updating_goldens() {
    const char* update = std::getenv("RENDU_UPDATE_GOLDEN");
    return update != nullptr && std::string(update) == "1";
}

// Exact but for rounding: at most 0.5% of the pixels may differ, by at most 3 levels.
void expect_golden(const app::Rgb8Image& image, const std::string& name) {
    const fs::path golden = fs::path(RENDU_TEXTURE_GOLDEN_DIR) / (name + ".png");
    app::write_image(output_dir() / (name + ".png"), image);
    if (updating_goldens()) {
        app::write_image(golden, image);
        GTEST_SKIP() << "wrote " << golden;
    }
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing (RENDU_UPDATE_GOLDEN=1 writes it)";
    const app::Rgb8Image want = app::read_image(golden);
    ASSERT_EQ(want.width, image.width);
    ASSERT_EQ(want.height, image.height);
    int differing = 0, worst = 0;
    for (std::size_t i = 0; i < want.rgb.size(); i += 3) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{want.rgb[i + c]} - int{image.rgb[i + c]}));
        if (d > 0) ++differing;
        worst = std::max(worst, d);
    }
    EXPECT_LE(differing, static_cast<int>(want.rgb.size() / 3 / 200)) << name << ": " << differing << " pixels differ";
    EXPECT_LE(worst, 3) << name;
}

bool have_shared() { return std::string(RENDU_SHARED_DIR) != "" && fs::exists(fs::path(RENDU_SHARED_DIR) / "seed_data" / "dino.ppm"); }

class HandoutScene : public ::testing::TestWithParam<std::string> {};

// The asset scenes assets/scenes/handout_NAME.json, which find the handout's data through a data folder.
TEST_P(HandoutScene, MatchesItsGoldenWithBothRasterizers) {
    if (!have_shared()) GTEST_SKIP() << "../shared/seed_data not found";
    app::Scene scene = app::load_scene(fs::path(RENDU_ASSET_SCENE_DIR) / ("handout_" + GetParam() + ".json"),
                                       {fs::path(RENDU_SHARED_DIR) / "seed_data"});
    expect_golden(render(scene), GetParam() + ".halfspace");
    // The classic path as the handout has it: scanline, screen-space (affine) uv.
    scene.settings.rasterizer = RasterizerKind::Scanline;
    scene.settings.interpolation = app::Interpolation::Affine;
    expect_golden(render(scene), GetParam() + ".scanline");
}

INSTANTIATE_TEST_SUITE_P(Textures, HandoutScene, ::testing::Values("dino", "plane", "dino_on_plane", "dino_white", "monkey"));

// Without its data folder, a handout scene fails on one line that names the scene, the key and the way out.
TEST(HandoutScene, WithoutItsDataNamesTheMissingFileAndTheDataOption) {
    const fs::path dir = output_dir();
    const CliRun r = run_rendu("'" + (fs::path(RENDU_ASSET_SCENE_DIR) / "handout_dino.json").string() +
                               "' -q --frames 1 --out '" + (dir / "no_data.png").string() + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(one_line_naming(r.err, "handout_dino.json: meshes[0].file: 'dino.obj' not found beside the scene")) << r.err;
    EXPECT_NE(r.err.find("--data DIR"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "no_data.png"));
}

// --data and RENDU_DATA both find it.
TEST(HandoutScene, DataOptionAndEnvironmentFindTheFiles) {
    if (!have_shared()) GTEST_SKIP() << "../shared/seed_data not found";
    const fs::path dir = output_dir();
    const std::string scene = (fs::path(RENDU_ASSET_SCENE_DIR) / "handout_monkey.json").string();
    const std::string data = (fs::path(RENDU_SHARED_DIR) / "seed_data").string();
    const CliRun by_option = run_rendu("'" + scene + "' -q --frames 1 --data '" + data + "' --out '" + (dir / "by_option.png").string() + "'");
    EXPECT_EQ(by_option.status, 0) << by_option.err;
    const CliRun by_env = run_rendu("'" + scene + "' -q --frames 1 --out '" + (dir / "by_env.png").string() + "'",
                                    "RENDU_DATA=/nowhere:'" + data + "'");
    EXPECT_EQ(by_env.status, 0) << by_env.err;
    EXPECT_EQ(app::read_image(dir / "by_option.png").rgb, app::read_image(dir / "by_env.png").rgb);
}

TEST(AssetScene, TexturedCheckerMatchesItsGolden) {
    app::Scene scene = app::load_scene(fs::path(RENDU_ASSET_SCENE_DIR) / "textured_checker.json");
    ASSERT_EQ(scene.model.textures.size(), 2u);
    expect_golden(render(scene), "textured_checker.halfspace");
    scene.settings.rasterizer = RasterizerKind::Scanline;
    expect_golden(render(scene), "textured_checker.scanline");
}

// [SECTION] glTF models with textures

const char* const kGltf[] = {"BoxTextured", "TextureCoordinateTest", "TextureSettingsTest", "TextureTransformTest",
                             "Avocado", "DamagedHelmet", "Duck", "CesiumMilkTruck"};

// The .gltf or .glb in models/gltf/NAME/; empty when there is none.
fs::path gltf_path(const std::string& name) {
    const fs::path dir = fs::path(RENDU_SHARED_DIR) / "models" / "gltf" / name;
    if (!fs::is_directory(dir)) return {};
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".gltf" || e.path().extension() == ".glb") return e.path();
    return {};
}

app::Scene model_scene(const fs::path& path, int size) {
    app::Scene scene;
    scene.name = path.string();
    scene.width = scene.height = size;
    scene.model = app::load_model(path);
    app::auto_fit(scene.model);
    scene.camera.azimuth_deg = 30.0f;
    scene.camera.elevation_deg = 20.0f;
    scene.camera.distance = 2.6f;
    scene.settings.cull_back = false;  // some of these are double-sided
    return scene;
}

TEST(GltfTextures, EveryTexturedModelRendersWithItsTextures) {
    if (std::string(RENDU_SHARED_DIR).empty()) GTEST_SKIP() << "../shared not found";
    for (const char* name : kGltf) {
        SCOPED_TRACE(name);
        const fs::path path = gltf_path(name);
        ASSERT_FALSE(path.empty()) << "no glTF file in models/gltf/" << name;
        app::Scene scene;
        ASSERT_NO_THROW(scene = model_scene(path, 96));
        ASSERT_FALSE(scene.model.textures.empty());
        bool mapped = false;
        for (const app::Mesh& m : scene.model.meshes)
            mapped = mapped || (m.material >= 0 && scene.model.materials[static_cast<std::size_t>(m.material)].base_color_texture >= 0 &&
                                m.uvs.size() == m.positions.size());
        EXPECT_TRUE(mapped);
        for (app::Shading s : {app::Shading::Unlit, app::Shading::Flat, app::Shading::Gouraud, app::Shading::Phong}) {
            scene.settings.shading = s;
            for (RasterizerKind r : {RasterizerKind::Halfspace, RasterizerKind::Scanline}) {
                scene.settings.rasterizer = r;
                app::Rgb8Image image;
                ASSERT_NO_THROW(image = render(scene));
                int lit = 0;
                for (std::size_t i = 0; i < image.rgb.size(); i += 3) lit += image.rgb[i] + image.rgb[i + 1] + image.rgb[i + 2] > 0;
                EXPECT_GT(lit, 96 * 96 / 20) << "shading " << static_cast<int>(s);
            }
        }
        EXPECT_LE(scene.textures->builds(), scene.model.textures.size());  // 8 frames, each texture built once
    }
}

// Every .gltf and .glb of the corpus, triangles, lines or points, draws something from a fitted three-quarter view.
TEST(GltfCorpusRender, EveryModelFileDrawsPixels) {
    if (std::string(RENDU_SHARED_DIR).empty()) GTEST_SKIP() << "../shared not found";
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(RENDU_SHARED_DIR) / "models" / "gltf")) {
        if (e.path().extension() != ".gltf" && e.path().extension() != ".glb") continue;
        SCOPED_TRACE(e.path().string());
        ++files;
        app::Scene scene;
        ASSERT_NO_THROW(scene = model_scene(e.path(), 96));
        const app::Rgb8Image image = render(scene);
        int lit = 0;
        for (std::size_t i = 0; i < image.rgb.size(); i += 3) lit += image.rgb[i] + image.rgb[i + 1] + image.rgb[i + 2] > 0;
        EXPECT_GT(lit, 20);
    }
    EXPECT_GE(files, 30);
}

TEST(GltfTextures, SomeMatchTheirGoldens) {
    if (std::string(RENDU_SHARED_DIR).empty()) GTEST_SKIP() << "../shared not found";
    for (const char* name : {"BoxTextured", "TextureCoordinateTest", "TextureTransformTest", "TextureSettingsTest", "Duck"}) {
        const fs::path path = gltf_path(name);
        ASSERT_FALSE(path.empty()) << name;
        app::Scene scene = model_scene(path, 160);
        scene.settings.cull_back = true;  // TextureSettingsTest's single-sided row shows a cross from behind
        scene.settings.shading = app::Shading::Phong;
        scene.settings.srgb = true;
        if (std::string(name).rfind("Texture", 0) == 0) {  // the test charts are read face on
            scene.camera.azimuth_deg = 0.0f;
            scene.camera.elevation_deg = 0.0f;
            scene.settings.shading = app::Shading::Unlit;
        }
        // TextureCoordinateTest faces -Z: seen from there, its labels read "Top Left" at the top left, unmirrored.
        if (std::string(name) == "TextureCoordinateTest") scene.camera.azimuth_deg = 180.0f;
        expect_golden(render(scene), std::string("gltf_") + name);
    }
}

}  // namespace
