#include "app/cli/render_overrides.h"

#include "app/cli/cli_choices.h"
#include "app/io/camera_poses.h"
#include "app/io/scene_3d_json.h"
#include "app/io/texture_files.h"
#include "app/scene/camera.h"
#include "app/scene/error.h"
#include "app/scene/model_cameras_lights.h"
#include "app/scene/model_textures.h"
#include "app/scene/scene.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

namespace app {
namespace {

// Three comma-separated numbers; `form` names them in the error, e.g. "AZ,EL,DIST".
glm::vec3 parse_triple(const std::string& text, const char* option, const char* form) {
    std::istringstream in(text);
    glm::vec3 v;
    char c1 = 0, c2 = 0;
    if (!(in >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',' || !in.eof() || !std::isfinite(v.x) || !std::isfinite(v.y) ||
        !std::isfinite(v.z))
        throw UsageError(std::string(option) + ": expected three numbers " + form + ", got '" + text + "'");
    return v;
}

}  // namespace

void add_render_options(CLI::App& cli, RenderOverrides& o) {
    const char* group = "Rendering (each also a scene key; the command line wins)";
    cli.add_option("--shading", o.shading, "unlit, flat, gouraud (Phong per vertex), phong (per fragment) or blinn")
        ->transform(choice_of(shading_names()))->group(group);
    cli.add_option("--view", o.view, "shaded, wireframe, shaded+wireframe, depth, normals or overdraw")
        ->transform(choice_of(view_names()))->group(group);
    cli.add_option("--raster", o.rasterizer, "halfspace (default: OpenGL's rules) or scanline (the handout's algorithm)")
        ->transform(choice_of(rasterizer_names()))->group(group);
    cli.add_option("--cull", o.cull_back, "back (default) or none")
        ->transform(choice_of(std::map<std::string, bool>{{"back", true}, {"none", false}}))->group(group);
    cli.add_option("--threads", o.threads, "Rasterizer threads; 0 = one per core (default)")->check(CLI::Range(0, 256))->group(group);
    cli.add_option("--camera", o.camera, "Orbit camera AZ,EL,DIST: azimuth and elevation in degrees, distance")->group(group);
    cli.add_option("--file-camera", o.file_camera,
                   "Look through camera N (from 0) of a glTF model file instead of orbiting; --fov, --near, --far still apply")
        ->check(CLI::Range(0, 1 << 20))->excludes("--camera")->group(group);
    cli.add_option("--fov", o.fov, "Vertical field of view in degrees (default 60)")->check(CLI::Range(0.01f, 179.0f))->group(group);
    cli.add_option("--intrinsics", o.intrinsics,
                   "Pinhole camera FX,FY,CX,CY in pixels, as OpenCV gives them (x right, y down, the top-left pixel's centre "
                   "at 0,0), instead of --fov")
        ->excludes("--fov")->group(group);
    cli.add_option("--pose", o.pose,
                   "Camera-to-world pose in OpenCV's axes (x right, y down, z forward): 16 numbers, a 4x4 matrix row by row "
                   "(or 12, its top rows), or a file of one pose a line, frame i looking from pose i (docs/scene.md)")
        ->excludes("--camera")->excludes("--file-camera")->group(group);
    cli.add_option("--near", o.near_plane, "Near plane distance (default 0.1)")->check(CLI::Range(1e-6f, 1e9f))->group(group);
    cli.add_option("--far", o.far_plane, "Far plane distance (default 100)")->check(CLI::Range(1e-6f, 1e30f))->group(group);
    cli.add_option("--light", o.light, "Point light X,Y,Z in view space (default: a headlight at the eye)")->group(group);
    cli.add_option("--ka", o.ka, "Ambient coefficient (default 0.2)")->check(CLI::Range(0.0f, 1e3f))->group(group);
    cli.add_option("--kd", o.kd, "Diffuse coefficient (default 0.8)")->check(CLI::Range(0.0f, 1e3f))->group(group);
    cli.add_option("--ks", o.ks, "Specular coefficient (default 0.6)")->check(CLI::Range(0.0f, 1e3f))->group(group);
    cli.add_option("--shininess", o.shininess, "Specular exponent (default 128)")->check(CLI::Range(0.0f, 1e4f))->group(group);
    cli.add_option("--fit", o.fit, "Centre the model and scale it to radius 1 (default: on for a bare model file)")
        ->transform(choice_of(on_off_choices()))
        ->expected(0, 1)->default_str("on")->group(group);
    cli.add_option("--texture", o.texture, "Image file (PPM, PNG, JPEG) mapped as the albedo of every mesh with uvs")->group(group);
    cli.add_option("--filter", o.filter, "Texture filter: nearest, bilinear or trilinear (default: each material's own)")
        ->transform(choice_of(filter_names()))->group(group);
    cli.add_option("--srgb", o.srgb, "Colour management: decode colour textures from sRGB, encode the image to sRGB (default off)")
        ->transform(choice_of(on_off_choices()))
        ->expected(0, 1)->default_str("on")->group(group);
    cli.add_option("--msaa", o.msaa,
                   "Anti-aliasing: N samples per pixel (1, 2, 4, 8 or 16; default 1), coverage and depth per sample, one "
                   "shading per pixel and triangle, box resolve; half-space rasterizer only")
        ->check(CLI::IsMember({1, 2, 4, 8, 16}))->group(group);
    cli.add_flag("--sample-shading", o.sample_shading, "With --msaa: shade every sample (supersampling), not once per pixel")->group(group);
    cli.add_option("--depth", o.depth,
                   "standard (default: OpenGL's, near at 0) or reversed (reversed-Z: near at 1, far at 0, greater-than test, "
                   "precise far away)")
        ->transform(choice_of(depth_mode_names()))->group(group);
    cli.add_flag("--infinite-far", o.infinite_far, "Perspective without a far plane (--far is then unused); best with --depth reversed")
        ->group(group);
    cli.add_flag("--stats", o.stats, "Print one JSON line: ms per frame (median, min), triangles in/clipped/culled/drawn, fragments")
        ->group(group);
    cli.add_option_function<std::string>(
           "--aov",
           [&o](const std::string& text) {
               std::string problem;
               const std::optional<AovSet> set = parse_aov_list(text, problem);
               if (!set) throw CLI::ValidationError("--aov", problem);
               o.aov = *set;
           },
           "With --frames: also write these buffers of each frame, from the same rasterization, as OpenEXR files "
           "beside it (frame.depth.exr, ...): a comma list of depth (linear view depth), normal (view space), "
           "position (world), uv, mesh_id and triangle_id (exact 32-bit ids; under --msaa, sample 0's). docs/aov.md")
        ->type_name("LIST")
        ->group(group);
}

RenderOverrides parse_render_overrides(const std::vector<std::string>& args) {
    RenderOverrides o;
    CLI::App cli("rendu's render options", "rendu");
    add_render_options(cli, o);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    try {
        cli.parse(reversed);
    } catch (const CLI::ParseError& e) {
        std::string message = e.what();
        for (char& ch : message) if (ch == '\n') ch = ' ';  // one line, as parse_cli gives it
        throw UsageError(message);
    }
    return o;
}

void apply_overrides(const RenderOverrides& o, Scene& scene) {
    RenderSettings& s = scene.settings;
    CameraSettings& c = scene.camera;
    if (!o.aov.empty()) scene.aovs = o.aov;
    if (o.shading) s.shading = *o.shading;
    if (o.view) s.view = *o.view;
    if (o.rasterizer) s.rasterizer = *o.rasterizer;
    if (o.cull_back) s.cull_back = *o.cull_back;
    if (o.threads) s.threads = *o.threads;
    if (!o.camera.empty()) {
        const glm::vec3 v = parse_triple(o.camera, "--camera", "AZ,EL,DIST");
        if (v.y < -90.0f || v.y > 90.0f || !(v.z > 0.0f)) throw UsageError("--camera: elevation must be in -90..90 and distance > 0");
        c.look_at_eye.reset();
        c.azimuth_deg = v.x;
        c.elevation_deg = v.y;
        c.distance = v.z;
    }
    if (o.file_camera) {
        const std::size_t count = scene.model.cameras.size();
        if (static_cast<std::size_t>(*o.file_camera) >= count)
            throw InputError(scene.name + ": --file-camera " + std::to_string(*o.file_camera) + ": " +
                             (count == 0 ? "the model has no cameras" : "the model has cameras 0.." + std::to_string(count - 1)));
        c = camera_from_file(scene.model.cameras[static_cast<std::size_t>(*o.file_camera)], scene.model);
    }
    if (o.fov) {
        c.fov_deg = *o.fov;
        c.intrinsics.reset();  // the command line's field of view wins over the scene's intrinsics
    }
    if (!o.intrinsics.empty()) {
        if (!c.perspective) throw UsageError("--intrinsics are a pinhole camera's: the scene's projection is orthographic");
        c.intrinsics = parse_intrinsics(o.intrinsics, "--intrinsics");
    }
    if (!o.pose.empty()) {
        std::error_code ec;
        scene.trajectory = std::filesystem::is_regular_file(o.pose, ec) ? read_poses(o.pose) : std::vector{parse_pose(o.pose, "--pose")};
        set_pose(c, scene.trajectory.front());
    } else if (!o.camera.empty() || o.file_camera) {
        scene.trajectory.clear();  // the command line's camera wins over the scene's poses
    }
    if (o.near_plane) c.near_plane = *o.near_plane;
    if (o.far_plane) c.far_plane = *o.far_plane;
    if (!(c.far_plane > c.near_plane)) throw UsageError("--far must be greater than --near");
    if (!o.light.empty()) {
        s.light.headlight = false;
        s.light.view_space = true;
        s.light.position = parse_triple(o.light, "--light", "X,Y,Z");
    }
    if (o.ka) s.phong.ka = *o.ka;
    if (o.kd) s.phong.kd = *o.kd;
    if (o.ks) s.phong.ks = *o.ks;
    if (o.shininess) s.phong.shininess = *o.shininess;
    if (o.filter) {
        s.filter = *o.filter;
        s.override_filter = true;
    }
    if (o.srgb) s.srgb = *o.srgb;
    if (o.msaa) s.msaa = *o.msaa;
    if (o.sample_shading) s.sample_shading = true;
    if (o.depth) s.depth = *o.depth;
    if (o.infinite_far) c.infinite_far = true;
    check_multisampling(s, o.msaa ? "--msaa" : scene.name);
    if (!o.texture.empty()) set_albedo_texture(scene.model, load_texture_image(o.texture), scene.name);
}

}  // namespace app
