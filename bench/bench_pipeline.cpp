// rendu's pipeline alone: raster::draw with each shaders_cpu/ shader on one procedural sphere (what a fragment costs
// per shading mode, and that a mode pays only for the varyings it interpolates), and the whole app::render_frame on
// the built-in scene at 1280x720 and 1920x1080, the viewer's 60 fps target, with its meshes drawn one by one against
// one batch. docs/benchmarks.md says how to read the counters.
#include "app/render/aov.h"
#include "app/render/renderer.h"
#include "app/report/report_scenes.h"
#include "app/scene/camera.h"
#include "app/scene/default_scene.h"
#include "app/scene/mesh_transform.h"
#include "app/scene/procedural_meshes.h"
#include "raster/draw_batch.h"
#include "raster/isa.h"
#include "shaders_cpu/debug_views.h"
#include "shaders_cpu/flat.h"
#include "shaders_cpu/gouraud.h"
#include "shaders_cpu/phong.h"
#include "shaders_cpu/textured.h"
#include "shaders_cpu/unlit.h"

#include <benchmark/benchmark.h>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <utility>

namespace {

using Clock = std::chrono::steady_clock;

struct Resolution {
    int width, height;
};
constexpr Resolution kResolutions[] = {{1280, 720}, {640, 480}};

// [SECTION] raster::draw per shader.

// One sphere, large on screen (about 0.75 of the image height) and dense enough to be smooth, so the cost is mostly
// per fragment; back faces are culled and it is convex, so every fragment shaded is a visible pixel (no overdraw).
struct SphereScene {
    app::Mesh plain;    // positions, normals, uvs: the uniform-albedo shaders
    app::Mesh colored;  // the same with vertex colours, for the shaders that interpolate them
    SphereScene() : plain(app::make_uv_sphere(64, 128, 1.0f)), colored(plain) {
        colored.colors.clear();
        for (const glm::vec3& p : colored.positions) colored.colors.push_back(p * 0.5f + 0.5f);
    }
};

const SphereScene& sphere_scene() {
    static const SphereScene scene;
    return scene;
}

// A 256 x 256 checker of 8 x 8 texels with its mip chain, for the textured shaders: the sphere's uvs repeat it
// 4 x 2 times, so the far side minifies and trilinear blends two levels.
const raster::Texture2D& checker_texture() {
    static const raster::Texture2D texture = [] {
        raster::Image<raster::Rgba8> image(256, 256);
        for (int y = 0; y < 256; ++y)
            for (int x = 0; x < 256; ++x)
                image(x, y) = ((x / 8 + y / 8) % 2) ? raster::Rgba8{230, 220, 200, 255} : raster::Rgba8{40, 60, 90, 255};
        return raster::Texture2D(image);
    }();
    return texture;
}

template <class S>
S make_shader(const app::Mesh& mesh, const Resolution& r) {
    S s;
    s.mesh = raster::MeshView{mesh.positions, mesh.normals, mesh.colors, mesh.uvs, mesh.triangles};
    const glm::mat4 view = glm::lookAt(glm::vec3(0.6f, 0.8f, 2.3f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::mat4 projection = glm::perspective(glm::radians(60.0f), static_cast<float>(r.width) / static_cast<float>(r.height), 0.1f, 100.0f);
    s.transforms = shaders::Transforms::make(view, projection);
    s.base_color = {0.85f, 0.25f, 0.2f};
    if constexpr (requires { s.distance; }) s.distance = shaders::DepthShader::ndc_z();  // the handout's z-buffer view
    if constexpr (requires { s.binding; }) {
        s.binding.texture = &checker_texture();
        s.binding.uv_matrix = glm::mat2(4.0f, 0.0f, 0.0f, 2.0f);
    }
    return s;  // lighting: the defaults, a white headlight
}

// What a draw-wide value picks in a shader that has it: the texture filter, the specular model.
struct DrawModes {
    raster::TextureFilter filter = raster::TextureFilter::Bilinear;
    shaders::Specular specular = shaders::Specular::Phong;
};

// Times raster::draw only (the clear before each frame is outside the timing): manual time, so that the two
// rasterizer threads count in wall-clock time.
template <class S>
void bm_draw(benchmark::State& state, bool colored, Resolution r, int threads, raster::Rasterizer rasterizer, const DrawModes& modes) {
    const app::Mesh& mesh = colored ? sphere_scene().colored : sphere_scene().plain;
    S shader = make_shader<S>(mesh, r);
    if constexpr (requires { shader.binding; }) shader.binding.sampler.filter = modes.filter;
    if constexpr (requires { shader.specular; }) shader.specular = modes.specular;
    raster::DrawState draw_state;
    draw_state.threads = threads;
    draw_state.rasterizer = rasterizer;
    raster::Framebuffer fb(r.width, r.height);
    const auto vertex_count = static_cast<std::uint32_t>(mesh.positions.size());
    double seconds = 0.0;
    unsigned long long fragments = 0, triangles = 0;
    for (auto _ : state) {
        fb.clear(raster::Color(0.0f));
        const auto t0 = Clock::now();
        const raster::DrawStats stats = raster::draw(shader, vertex_count, mesh.triangles, draw_state, fb);
        const auto t1 = Clock::now();
        benchmark::DoNotOptimize(fb.color.data());
        const double s = std::chrono::duration<double>(t1 - t0).count();
        state.SetIterationTime(s);
        seconds += s;
        fragments += stats.fragments_shaded;
        triangles = stats.triangles_drawn;
    }
    const double iterations = static_cast<double>(state.iterations());
    state.counters["varying_floats"] = raster::kFloatCount<typename S::Varyings>;
    state.counters["fragments"] = static_cast<double>(fragments) / iterations;  // per frame
    state.counters["triangles"] = static_cast<double>(triangles);
    state.counters["fragments_per_s"] = static_cast<double>(fragments) / seconds;
    state.counters["ns_per_fragment"] = seconds * 1e9 / static_cast<double>(fragments);
}

template <class S>
void register_draw(const std::string& shader_name, bool colored, DrawModes modes = {}) {
    for (const Resolution& r : kResolutions)
        for (const raster::Rasterizer rasterizer : {raster::Rasterizer::Halfspace, raster::Rasterizer::Scanline})
            for (const int threads : {1, 2}) {
                const std::string name = "draw/" + shader_name + "/" + std::to_string(r.width) + "x" + std::to_string(r.height) + "/" +
                                         (rasterizer == raster::Rasterizer::Halfspace ? "halfspace" : "scanline") +
                                         "/threads:" + std::to_string(threads);
                benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) { bm_draw<S>(st, colored, r, threads, rasterizer, modes); })
                    ->UseManualTime()
                    ->Unit(benchmark::kMillisecond);
            }
}

// [SECTION] app::render_frame on the built-in scene.

// The whole frame as the viewer asks for it: clear, shader choice per mesh, four meshes (about 15k triangles).
// msaa > 1: that many samples per pixel, shaded once per pixel, or at every sample with sample_shading.
// The built-in scene at width x height, drawn with Phong, these threads and these samples.
struct BuiltInFrame {
    app::Scene scene;
    app::RenderSettings settings;
    BuiltInFrame(int width, int height, int threads, int msaa, app::Scene s = app::default_scene()) : scene(std::move(s)) {
        scene.width = width;
        scene.height = height;
        settings = scene.settings;
        settings.shading = app::Shading::Phong;
        settings.threads = threads;
        settings.msaa = msaa;
    }
};

// Runs `body` once per iteration, timed by hand (UseManualTime), and sets the ms_per_frame counter.
template <class Body>
void time_frames(benchmark::State& state, Body&& body) {
    double seconds = 0.0;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        body();
        const double s = std::chrono::duration<double>(Clock::now() - t0).count();
        state.SetIterationTime(s);
        seconds += s;
    }
    state.counters["ms_per_frame"] = seconds * 1e3 / static_cast<double>(state.iterations());
}

void bm_render_frame(benchmark::State& state, int width, int height, int threads, int msaa, bool sample_shading,
                     app::Scene scene = app::default_scene()) {
    BuiltInFrame f(width, height, threads, msaa, std::move(scene));
    f.settings.sample_shading = sample_shading;
    raster::Framebuffer frame;
    app::FrameStats stats;
    time_frames(state, [&] {
        stats = app::render_frame(f.scene, f.scene.camera, f.settings, frame);
        benchmark::DoNotOptimize(frame.color.data());
    });
    state.counters["fps"] = 1e3 / state.counters["ms_per_frame"];
    state.counters["fragments"] = static_cast<double>(stats.fragments_shaded);
    state.counters["triangles"] = static_cast<double>(stats.triangles_in);
}

// The --aov buffers of the same frame (app::render_aovs), its colour drawn once before: the visibility pass, then what
// each asked buffer takes from the pixel's triangle. Against render_frame above, what --aov adds to a frame.
void bm_render_aovs(benchmark::State& state, int width, int height, int threads, int msaa, app::AovSet set) {
    BuiltInFrame f(width, height, threads, msaa);
    raster::Framebuffer colour;
    app::render_frame(f.scene, f.scene.camera, f.settings, colour);
    app::AovBuffers buffers;  // reused, as a program rendering frame after frame would
    time_frames(state, [&] {
        app::render_aovs(f.scene, f.scene.camera, f.settings, colour, set, buffers);
        benchmark::DoNotOptimize(buffers.covered.data());
    });
}

using FramePhong = shaders::PhongShader<shaders::Albedo::VertexColor>;

// The built-in scene's meshes as Phong draws, without the rest of render_frame.
std::vector<FramePhong> default_scene_draws(const app::Scene& scene, int width, int height) {
    const glm::mat4 view = app::view_from_world(scene.camera);
    const glm::mat4 projection = app::clip_from_view(scene.camera, static_cast<float>(width) / static_cast<float>(height));
    std::vector<FramePhong> draws;
    for (const app::Mesh& mesh : scene.model.meshes) {
        FramePhong s;
        s.mesh = {mesh.positions, mesh.normals, mesh.colors, mesh.uvs, mesh.triangles};
        s.transforms = shaders::Transforms::make(view * mesh.world_from_model, projection);
        s.lighting.light.position_view = glm::vec3(view * glm::vec4(scene.settings.light.position, 1.0f));
        draws.push_back(s);
    }
    return draws;
}

// Many small draws: a 16 x 12 grid of spheres of 528 triangles each, 192 draws of one mesh, most of the frame covered.
std::vector<FramePhong> sphere_grid_draws(const app::Mesh& sphere, int width, int height) {
    const glm::mat4 projection = glm::perspective(glm::radians(60.0f), static_cast<float>(width) / static_cast<float>(height), 0.5f, 50.0f);
    std::vector<FramePhong> draws;
    for (int j = 0; j < 12; ++j)
        for (int i = 0; i < 16; ++i) {
            FramePhong s;
            s.mesh = {sphere.positions, sphere.normals, sphere.colors, sphere.uvs, sphere.triangles};
            const glm::vec3 at(0.62f * (static_cast<float>(i) - 7.5f), 0.62f * (static_cast<float>(j) - 5.5f), -7.0f);
            s.transforms = shaders::Transforms::make(glm::translate(glm::mat4(1.0f), at), projection);
            s.lighting.light.position_view = {2.0f, 3.0f, 0.0f};
            draws.push_back(s);
        }
    return draws;
}

// A frame of draws, each its own raster::draw (its own binning pass and barriers) or all in one DrawBatch (one
// binning pass for the frame): what batching buys, side by side.
void bm_frame_draws(benchmark::State& state, const std::vector<FramePhong>& draws, int width, int height, int threads, bool batched) {
    raster::DrawState draw_state;
    draw_state.threads = threads;
    raster::Framebuffer frame(width, height);
    double seconds = 0.0;
    for (auto _ : state) {
        const auto t0 = Clock::now();
        frame.clear(raster::Color(0.1f));
        if (batched) {
            raster::DrawBatch batch(frame, threads);
            for (const FramePhong& s : draws) batch.add(s, static_cast<std::uint32_t>(s.mesh.positions.size()), s.mesh.triangles, draw_state);
            batch.submit();
        } else {
            for (const FramePhong& s : draws)
                raster::draw(s, static_cast<std::uint32_t>(s.mesh.positions.size()), s.mesh.triangles, draw_state, frame);
        }
        const auto t1 = Clock::now();
        benchmark::DoNotOptimize(frame.color.data());
        const double elapsed = std::chrono::duration<double>(t1 - t0).count();
        state.SetIterationTime(elapsed);
        seconds += elapsed;
    }
    state.counters["ms_per_frame"] = seconds * 1e3 / static_cast<double>(state.iterations());
    state.counters["draws"] = static_cast<double>(draws.size());
}

void register_frame_draws(const std::string& scene_name, std::vector<FramePhong> draws, int width, int height) {
    const auto shared = std::make_shared<const std::vector<FramePhong>>(std::move(draws));
    for (const int threads : {1, 2})
        for (const bool batched : {false, true}) {
            const std::string name = "frame_draws/" + scene_name + "/" + std::to_string(width) + "x" + std::to_string(height) +
                                     (batched ? "/one_batch" : "/one_draw_per_mesh") + "/threads:" + std::to_string(threads);
            benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) { bm_frame_draws(st, *shared, width, height, threads, batched); })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
        }
}

}  // namespace

int main(int argc, char** argv) {
    using namespace shaders;
    register_draw<UnlitShader<Albedo::Uniform>>("unlit", false);
    register_draw<UnlitShader<Albedo::VertexColor>>("unlit_vertex_color", true);
    register_draw<FlatShader<Albedo::Uniform>>("flat", false);
    register_draw<GouraudShader<Albedo::Uniform>>("gouraud", false);
    register_draw<PhongShader<Albedo::Uniform>>("phong", false);
    register_draw<PhongShader<Albedo::VertexColor>>("phong_vertex_color", true);
    register_draw<PhongShader<Albedo::Uniform>>("blinn", false, {.specular = Specular::Blinn});
    using raster::TextureFilter;
    register_draw<TexturedUnlitShader<Albedo::Texture, Sampling::Level0>>("textured_unlit_nearest", false, {.filter = TextureFilter::Nearest});
    register_draw<TexturedGouraudShader<Sampling::Level0>>("textured_gouraud_bilinear", false, {.filter = TextureFilter::Bilinear});
    register_draw<TexturedPhongShader<Albedo::Texture, Sampling::Level0>>("textured_phong_bilinear", false, {.filter = TextureFilter::Bilinear});
    register_draw<TexturedPhongShader<Albedo::Texture, Sampling::Mipmapped>>("textured_phong_trilinear", false, {.filter = TextureFilter::Trilinear});
    register_draw<DepthShader>("depth", false);
    register_draw<NormalsShader>("normals", false);
    // 1920x1080 is the viewer's full-HD window: a frame there must leave room for 60 fps.
    // Multisampling at full HD: 4 and 8 samples shaded once per pixel, and 4 shaded per sample, against msaa:1.
    struct FrameCase {
        glm::ivec2 size;
        int msaa;
        bool sample_shading;
    };
    const FrameCase frame_cases[] = {{{1280, 720}, 1, false}, {{1920, 1080}, 1, false}, {{1920, 1080}, 4, false},
                                     {{1920, 1080}, 8, false}, {{1920, 1080}, 4, true}};
    for (const FrameCase& c : frame_cases)
        for (const int threads : {1, 2}) {
            const std::string msaa = c.msaa == 1 ? "" : "/msaa:" + std::to_string(c.msaa) + (c.sample_shading ? "/sample_shading" : "");
            const std::string name = "render_frame/default_scene/" + std::to_string(c.size.x) + "x" + std::to_string(c.size.y) + "/phong" +
                                     msaa + "/threads:" + std::to_string(threads);
            benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
                bm_render_frame(st, c.size.x, c.size.y, threads, c.msaa, c.sample_shading);
            })->UseManualTime()->Unit(benchmark::kMillisecond);
        }
    // The report's thin features (rendu report, 640x480), whose target is 4 samples at most 1.6 times one: thin wedges,
    // posts and wires, where most pixels a triangle meets are at its edges.
    for (const int msaa : {1, 4})
        for (const int threads : {1, 2}) {
            const std::string name = std::string("render_frame/thin_features/640x480/phong") + (msaa == 1 ? "" : "/msaa:4") +
                                     "/threads:" + std::to_string(threads);
            benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
                bm_render_frame(st, 640, 480, threads, msaa, false, app::thin_features_scene());
            })->UseManualTime()->Unit(benchmark::kMillisecond);
        }
    // --aov at full HD: the ids alone (the visibility pass and its decoding), and every buffer.
    app::AovSet ids, every;
    ids.add(app::Aov::MeshId);
    ids.add(app::Aov::TriangleId);
    for (const auto& [aov_name, aov] : app::kAovNames) every.add(aov);
    for (const auto& [set_name, set] : {std::pair{"ids", ids}, std::pair{"all", every}})
        for (const int msaa : {1, 4})
            for (const int threads : {1, 2}) {
                const std::string name = std::string("render_aovs/default_scene/1920x1080/") + set_name + (msaa == 1 ? "" : "/msaa:4") +
                                         "/threads:" + std::to_string(threads);
                benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
                    bm_render_aovs(st, 1920, 1080, threads, msaa, set);
                })->UseManualTime()->Unit(benchmark::kMillisecond);
            }
    // The scenes and meshes live to the end of main, while the benchmarks run.
    const app::Scene built_in = app::default_scene();
    register_frame_draws("default_scene", default_scene_draws(built_in, 1920, 1080), 1920, 1080);
    app::Mesh small_sphere = app::make_uv_sphere(12, 24, 0.28f);
    app::fill_color(small_sphere, {0.8f, 0.5f, 0.3f});
    register_frame_draws("sphere_grid_192", sphere_grid_draws(small_sphere, 1280, 720), 1280, 720);
    benchmark::AddCustomContext("hardware_concurrency", std::to_string(std::thread::hardware_concurrency()));
    benchmark::AddCustomContext("rendu_isa", raster::isa_name(raster::active_isa()));
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
