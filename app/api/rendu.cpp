// The library's interface (include/rendu/rendu.h) over the app's own layers: the command line's loader, render_frame
// and the --aov buffers. Every error of theirs becomes rendu::Error with the same message.
#include "rendu/rendu.h"

#include "app/api/mesh_arrays.h"
#include "app/cli/cli.h"
#include "app/cli/input.h"
#include "app/io/camera_poses.h"
#include "app/io/scene_3d_json.h"
#include "app/io/scene_json.h"
#include "app/render/aov.h"
#include "app/render/renderer.h"
#include "app/scene/camera.h"
#include "app/scene/default_scene.h"
#include "app/scene/error.h"
#include "app/scene/mesh_bounds.h"
#include "raster/error.h"
#include "raster/multisample.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

namespace rendu {

struct Scene::Content {
    app::Scene scene;
};

namespace {

// Runs `body`, turning the app's errors into rendu::Error with their message.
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
        throw Error(e.what());
    } catch (const std::bad_alloc&) {
        throw Error("out of memory");
    }
}

Scene make_scene(app::Scene scene) { return Scene(std::make_shared<const Scene::Content>(Scene::Content{std::move(scene)})); }

// The frame's camera and settings: the scene's, with what the options give.
void apply(const RenderOptions& o, const app::Scene& scene, app::CameraSettings& camera, app::RenderSettings& settings, int& width, int& height) {
    width = o.width > 0 ? o.width : scene.width;
    height = o.height > 0 ? o.height : scene.height;
    if (o.width < 0 || o.height < 0 || width > app::kMaxImageSide || height > app::kMaxImageSide)
        throw Error("size " + std::to_string(o.width) + "x" + std::to_string(o.height) + ": each side must be 1.." +
                    std::to_string(app::kMaxImageSide) + " (0: the scene's)");
    if (!raster::is_valid_sample_count(o.msaa)) throw Error("msaa " + std::to_string(o.msaa) + ": must be 1, 2, 4, 8 or 16");
    settings.msaa = o.msaa;
    if (o.threads < 0) throw Error("threads " + std::to_string(o.threads) + ": must be 0 (one per core) or more");
    settings.threads = o.threads;
    if (!o.shading.empty()) {
        const auto& names = app::shading_names();
        const auto it = names.find(o.shading);
        if (it == names.end()) throw Error("shading '" + o.shading + "': expected unlit, flat, gouraud, phong or blinn");
        settings.shading = it->second;
    }
    if (o.orbit) {
        const auto [azimuth, elevation, distance] = *o.orbit;
        if (!(elevation >= -90.0f && elevation <= 90.0f) || !(distance > 0.0f) || !std::isfinite(azimuth))
            throw Error("orbit: elevation must be in -90..90 and distance > 0");
        camera.look_at_eye.reset();
        camera.azimuth_deg = azimuth;
        camera.elevation_deg = elevation;
        camera.distance = distance;
    }
    if (o.pose) {
        glm::mat4 pose;
        if (const std::string problem = app::pose_from_numbers(std::vector<float>(o.pose->begin(), o.pose->end()), pose); !problem.empty())
            throw Error("pose: " + problem);
        app::set_pose(camera, pose);
    }
    if (o.intrinsics) {
        const Intrinsics& k = *o.intrinsics;
        if (!(k.fx > 0.0f) || !(k.fy > 0.0f) || !std::isfinite(k.fx) || !std::isfinite(k.fy))
            throw Error("intrinsics: the focal lengths fx and fy must be positive");
        if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) throw Error("intrinsics: the principal point cx, cy must be finite numbers");
        camera.perspective = true;
        camera.intrinsics = app::Intrinsics{k.fx, k.fy, k.cx, k.cy};
    }
    if (o.near_plane) camera.near_plane = *o.near_plane;
    if (o.far_plane) camera.far_plane = *o.far_plane;
    if (!(camera.near_plane > 0.0f) || !(camera.far_plane > camera.near_plane))
        throw Error("near and far: need 0 < near < far");
}

// Rows of RGBA into rows of RGB: the one copy of the colour.
std::vector<std::uint8_t> rgb_of(const raster::Image<raster::Rgba8>& image) {
    std::vector<std::uint8_t> rgb(image.size() * 3);
    const raster::Rgba8* p = image.data();
    for (std::size_t i = 0; i < image.size(); ++i) {
        rgb[3 * i] = p[i].r;
        rgb[3 * i + 1] = p[i].g;
        rgb[3 * i + 2] = p[i].b;
    }
    return rgb;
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
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": no such file");
        app::Options options;
        options.input = path;
        options.render.fit = fit;
        return make_scene(app::load_input(options));
    });
}

Scene Scene::from_meshes(const std::vector<Mesh>& meshes, bool fit) {
    return translating_errors([&] {
        app::Scene scene;
        scene.name = "arrays";
        for (std::size_t i = 0; i < meshes.size(); ++i) scene.model.meshes.push_back(mesh_from_arrays(meshes[i], i));
        if (fit) app::auto_fit(scene.model);
        return make_scene(std::move(scene));
    });
}

Scene Scene::built_in() {
    return translating_errors([] { return make_scene(app::default_scene()); });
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

Frame render(const Scene& scene_in, const RenderOptions& options) {
    return translating_errors([&] {
        const app::Scene& scene = scene_in.content().scene;
        app::CameraSettings camera = scene.camera;
        app::RenderSettings settings = scene.settings;
        int width = 0, height = 0;
        apply(options, scene, camera, settings, width, height);
        app::AovSet set;
        for (const std::string& name : options.aovs) {
            const std::optional<app::Aov> aov = app::aov_from_name(name);
            if (!aov) throw Error("unknown buffer '" + name + "'; the buffers are " + app::aov_name_list());
            set.add(*aov);
        }
        if (!set.empty()) app::check_aov_scene(scene, settings);
        // render_frame sizes the frame from the scene: a copy with the frame's size, sharing its meshes' memory would
        // be better, but a Scene's fields are values; the size alone is what changes.
        raster::Framebuffer frame(width, height);
        const app::FrameStats s = app::render_frame(scene, camera, settings, frame, true);
        Frame out;
        out.width = width;
        out.height = height;
        out.color = rgb_of(frame.color);
        out.stats = {s.ms, s.triangles_in, s.triangles_clipped, s.triangles_culled, s.triangles_drawn, s.fragments_shaded};
        if (set.empty()) return out;
        const app::AovBuffers b = app::render_aovs(scene, camera, settings, frame, set);
        if (set.has(app::Aov::Depth)) out.depth = floats_of(b.depth);
        if (set.has(app::Aov::Normal)) out.normal = floats_of(b.normal);
        if (set.has(app::Aov::Position)) out.position = floats_of(b.position);
        if (set.has(app::Aov::Uv)) out.uv = floats_of(b.uv);
        if (set.has(app::Aov::MeshId)) out.mesh_id.assign(b.mesh_id.data(), b.mesh_id.data() + b.mesh_id.size());
        if (set.has(app::Aov::TriangleId)) out.triangle_id.assign(b.triangle_id.data(), b.triangle_id.data() + b.triangle_id.size());
        return out;
    });
}

}  // namespace rendu
