// The library's interface (include/rendu/rendu.h) over the app's own layers: the command line's loader, its render
// options' parser and checks, render_frame and the --aov buffers. Their errors become rendu::Error with the same
// message, so that a program or a Python script is told what the command line would tell.
#include "rendu/rendu.h"

#include "app/api/mesh_arrays.h"
#include "app/cli/cli.h"
#include "app/cli/input.h"
#include "app/cli/render_overrides.h"
#include "app/io/image_io.h"
#include "app/render/aov.h"
#include "app/render/renderer.h"
#include "app/scene/default_scene.h"
#include "app/scene/error.h"
#include "app/scene/mesh_bounds.h"
#include "raster/error.h"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <string>
#include <utility>

namespace rendu {

struct Scene::Content {
    app::Scene scene;
};

struct SceneAccess {
    static Scene make(app::Scene scene) { return Scene(std::make_shared<const Scene::Content>(Scene::Content{std::move(scene)})); }
    static const app::Scene& of(const Scene& s) { return s.content_->scene; }
};

namespace {

// Runs `body`, turning the app's refusals into rendu::Error with their message. A broken contract is rendu's own bug,
// reported as such; running out of memory stays std::bad_alloc.
template <class Body>
auto translating_errors(Body&& body) -> decltype(body()) {
    try {
        return body();
    } catch (const Error&) {
        throw;
    } catch (const app::InputError& e) {
        throw Error(e.what());
    } catch (const app::UsageError& e) {
        throw Error(e.what());
    } catch (const raster::ContractError& e) {
        throw std::logic_error(std::string("rendu: internal error: ") + e.what());
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(e.what());
    }
}

// The shortest text that reads back as the same float: the option's value exactly as given.
std::string text_of(float value) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    return std::string(buffer, end);
}

template <std::size_t N>
std::string joined(const std::array<float, N>& values, char separator) {
    std::string s;
    for (std::size_t i = 0; i < N; ++i) (s += i ? std::string(1, separator) : "") += text_of(values[i]);
    return s;
}

// The options as the command line's arguments, so that its parser checks them and words its messages.
std::vector<std::string> command_line_of(const RenderOptions& o) {
    std::vector<std::string> args;
    const auto add = [&](const char* option, std::string value) {
        args.emplace_back(option);
        args.push_back(std::move(value));
    };
    if (o.orbit) add("--camera", joined(*o.orbit, ','));
    if (o.pose) add("--pose", joined(*o.pose, ' '));
    if (o.intrinsics) add("--intrinsics", joined(std::array{o.intrinsics->fx, o.intrinsics->fy, o.intrinsics->cx, o.intrinsics->cy}, ','));
    if (o.near_plane) add("--near", text_of(*o.near_plane));
    if (o.far_plane) add("--far", text_of(*o.far_plane));
    if (!o.shading.empty()) add("--shading", o.shading);
    add("--msaa", std::to_string(o.msaa));
    add("--threads", std::to_string(o.threads));
    if (!o.aovs.empty()) {
        std::string list;
        for (const std::string& a : o.aovs) (list += list.empty() ? "" : ",") += a;
        add("--aov", list);
    }
    return args;
}

// A look-at camera, which the command line gives through a scene's camera.eye, target and up: checked as the scene
// key is, and alone (an orbit or a pose places the camera too).
void look_from(const LookAt& l, const RenderOptions& o, app::CameraSettings& camera) {
    if (o.orbit || o.pose) throw Error("look_at: give one of orbit, look_at and pose");
    const glm::vec3 eye(l.eye[0], l.eye[1], l.eye[2]), target(l.target[0], l.target[1], l.target[2]), up(l.up[0], l.up[1], l.up[2]);
    for (const glm::vec3& v : {eye, target, up})
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) throw Error("look_at: eye, target and up must be finite numbers");
    if (eye == target) throw Error("look_at: eye and target must differ");
    if (up == glm::vec3(0.0f)) throw Error("look_at: up must not be zero");
    camera.look_at_eye = eye;
    camera.target = target;
    camera.up = up;
}

template <class V>
std::vector<float> floats_of(const raster::Image<V>& image) {
    std::vector<float> out(image.size() * sizeof(V) / sizeof(float));
    std::copy_n(reinterpret_cast<const float*>(image.data()), out.size(), out.data());
    return out;
}

}  // namespace

Scene::Scene(std::shared_ptr<const Content> content) : content_(std::move(content)) {}

Scene Scene::load(const std::string& path, bool fit) {
    return translating_errors([&] {
        std::string checked = path;
        // The command line's own check of its scene argument, and its words.
        if (const std::string problem = CLI::ExistingFile(checked); !problem.empty()) throw Error("scene: " + problem);
        app::Options options;
        options.input = path;
        options.render.fit = fit;
        return SceneAccess::make(app::load_input(options));
    });
}

Scene Scene::from_meshes(const std::vector<Mesh>& meshes, bool fit) {
    return translating_errors([&] {
        app::Scene scene;
        scene.name = "arrays";
        for (std::size_t i = 0; i < meshes.size(); ++i) scene.model.meshes.push_back(app::mesh_from_arrays(meshes[i], i));
        if (fit) app::auto_fit(scene.model);
        return SceneAccess::make(std::move(scene));
    });
}

Scene Scene::built_in() {
    return translating_errors([] { return SceneAccess::make(app::default_scene()); });
}

int Scene::width() const { return content_->scene.width; }
int Scene::height() const { return content_->scene.height; }
std::size_t Scene::mesh_count() const { return content_->scene.model.meshes.size(); }
std::size_t Scene::triangle_count() const {
    std::size_t n = 0;
    for (const app::Mesh& m : content_->scene.model.meshes) n += m.triangles.size();
    return n;
}
const std::string& Scene::name() const { return content_->scene.name; }
const std::vector<std::string>& Scene::warnings() const { return content_->scene.model.warnings; }

Frame render(const Scene& drawn, const RenderOptions& options) {
    return translating_errors([&] {
        const app::Scene& scene = SceneAccess::of(drawn);
        // The options go through the command line's parser onto a shell of the scene: its camera, settings and size,
        // not its meshes, which are only read.
        app::Scene shell;
        shell.name = scene.name;
        shell.camera = scene.camera;
        shell.settings = scene.settings;
        shell.trajectory = scene.trajectory;
        app::apply_overrides(app::parse_render_overrides(command_line_of(options)), shell);
        if (options.look_at) look_from(*options.look_at, options, shell.camera);
        const int width = options.width != 0 ? options.width : scene.width, height = options.height != 0 ? options.height : scene.height;
        const auto [w, h] = app::parse_size(std::to_string(width) + "x" + std::to_string(height));
        if (!shell.aovs.empty()) app::check_aov_scene(scene, shell.settings);
        // Kept from call to call on each thread, as render_3d keeps its samples: a fresh frame's pages cost more than
        // drawing it (the first touch of each page is a fault).
        thread_local raster::Framebuffer frame;
        frame.resize(w, h);
        const app::FrameStats s = app::render_frame(scene, shell.camera, shell.settings, frame, true);
        Frame out;
        out.width = w;
        out.height = h;
        out.color = app::to_rgb8(frame.color).rgb;  // the one copy of the colour: RGBA rows as RGB rows
        out.stats = {s.ms, s.triangles_in, s.triangles_clipped, s.triangles_culled, s.triangles_drawn, s.fragments_shaded};
        if (shell.aovs.empty()) return out;
        thread_local app::AovBuffers b;
        app::render_aovs(scene, shell.camera, shell.settings, frame, shell.aovs, b);
        if (b.set.has(app::Aov::Depth)) out.depth = floats_of(b.depth);
        if (b.set.has(app::Aov::Normal)) out.normal = floats_of(b.normal);
        if (b.set.has(app::Aov::Position)) out.position = floats_of(b.position);
        if (b.set.has(app::Aov::Uv)) out.uv = floats_of(b.uv);
        if (b.set.has(app::Aov::MeshId)) out.mesh_id.assign(b.mesh_id.data(), b.mesh_id.data() + b.mesh_id.size());
        if (b.set.has(app::Aov::TriangleId)) out.triangle_id.assign(b.triangle_id.data(), b.triangle_id.data() + b.triangle_id.size());
        return out;
    });
}

}  // namespace rendu
