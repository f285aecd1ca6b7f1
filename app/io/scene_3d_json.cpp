#include "app/io/scene_3d_json.h"

#include "app/io/camera_poses.h"
#include "app/io/model_loader.h"
#include "app/io/texture_files.h"
#include "app/scene/camera.h"
#include "app/scene/error.h"
#include "app/scene/mesh_bounds.h"
#include "app/scene/mesh_transform.h"
#include "app/scene/model_textures.h"
#include "app/scene/procedural_meshes.h"
#include "raster/multisample.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <string>

namespace app {

const std::map<std::string, Shading>& shading_names() {
    static const std::map<std::string, Shading> names{
        {"unlit", Shading::Unlit}, {"flat", Shading::Flat}, {"gouraud", Shading::Gouraud}, {"phong", Shading::Phong}, {"blinn", Shading::Blinn}};
    return names;
}
const std::map<std::string, ViewMode>& view_names() {
    static const std::map<std::string, ViewMode> names{{"shaded", ViewMode::Shaded},       {"wireframe", ViewMode::Wireframe},
                                                       {"shaded+wireframe", ViewMode::ShadedWireframe},
                                                       {"depth", ViewMode::Depth},         {"normals", ViewMode::Normals},
                                                       {"overdraw", ViewMode::Overdraw}};
    return names;
}
const std::map<std::string, RasterizerKind>& rasterizer_names() {
    static const std::map<std::string, RasterizerKind> names{{"halfspace", RasterizerKind::Halfspace}, {"scanline", RasterizerKind::Scanline}};
    return names;
}

const std::map<std::string, Filter>& filter_names() {
    static const std::map<std::string, Filter> names{{"nearest", Filter::Nearest}, {"bilinear", Filter::Bilinear}, {"trilinear", Filter::Trilinear}};
    return names;
}

const std::map<std::string, DepthMode>& depth_mode_names() {
    static const std::map<std::string, DepthMode> names{{"standard", DepthMode::Standard}, {"reversed", DepthMode::Reversed}};
    return names;
}

void check_multisampling(const RenderSettings& settings, const std::string& where) {
    if (!raster::is_valid_sample_count(settings.msaa))
        throw UsageError(where + ": msaa must be 1, 2, 4, 8 or 16 samples, not " + std::to_string(settings.msaa));
    if (settings.msaa > 1 && settings.rasterizer != RasterizerKind::Halfspace)
        throw UsageError(where + ": msaa " + std::to_string(settings.msaa) + " needs the half-space rasterizer (the scanline one has one sample per pixel)");
}

namespace {

// A mesh's "texture": an image file, or {"checker": cells, "size": pixels, "colors": [a, b]} made here.
TextureImage parse_texture(const Node& n, const FileSearch& files) {
    if (n.value().is_string()) return load_texture_image(files.find(n));
    n.expect_object({"checker", "size", "colors"});
    const int cells = n.at("checker").integer(1, 4096);
    const int size = n.has("size") ? n.at("size").integer(1, 8192) : 256;
    if (size < cells) n.fail("'size' must be at least 'checker' (one pixel per cell)");
    raster::Color a(1.0f), b(0.0f);
    if (n.has("colors")) {
        const Node colors = n.at("colors");
        colors.array_size(2, 2, "two colours [a, b]");
        a = colors.item(0).color();
        b = colors.item(1).color();
    }
    return make_checker_image(cells, size, a, b);
}

Model builtin_mesh(const Node& n) {
    static const std::map<std::string, int> kinds{{"sphere", 0}, {"cube", 1}, {"plane", 2}, {"torus", 3}};
    Model model;
    model.source = "built-in";
    switch (n.choice(kinds)) {
        case 0: model.meshes.push_back(make_uv_sphere(32, 64)); break;
        case 1: model.meshes.push_back(make_cube()); break;
        case 2: model.meshes.push_back(make_plane()); break;
        default: model.meshes.push_back(make_torus()); break;
    }
    return model;
}

// Raw triangles, the handout's §6 render(p0, p1, p2, c0, c1, c2, n0, n1, n2): positions, optional per-vertex colours
// and normals (renormalised; missing ones are computed from the faces), optional indices (default: consecutive triples).
Model triangles_mesh(const Node& n) {
    n.expect_object({"positions", "colors", "normals", "indices"});
    const Node positions = n.at("positions");
    if (!positions.value().is_array() || positions.value().size() < 3) positions.fail("expected a list of at least 3 points [x, y, z]");
    Mesh mesh;
    mesh.name = "triangles";
    for (std::size_t i = 0; i < positions.value().size(); ++i) mesh.positions.push_back(positions.item(i).vec3());
    const std::size_t count = mesh.positions.size();
    const std::string per_vertex = std::to_string(count) + " entries, one per position";
    if (n.has("colors")) {
        const Node colors = n.at("colors");
        colors.array_size(count, count, per_vertex.c_str());
        for (std::size_t i = 0; i < count; ++i) mesh.colors.push_back(colors.item(i).color());
    }
    if (n.has("indices")) {
        const Node indices = n.at("indices");
        if (!indices.value().is_array() || indices.value().empty()) indices.fail("expected a list of triangles [i, j, k]");
        const long last = static_cast<long>(count) - 1;
        for (std::size_t t = 0; t < indices.value().size(); ++t) {
            const Node tri = indices.item(t);
            tri.array_size(3, 3, "3 vertex indices [i, j, k]");
            mesh.triangles.push_back({static_cast<unsigned>(tri.item(0).integer(0, last)), static_cast<unsigned>(tri.item(1).integer(0, last)),
                                      static_cast<unsigned>(tri.item(2).integer(0, last))});
        }
    } else {
        if (count % 3 != 0) positions.fail("expected a multiple of 3 points without 'indices', got " + std::to_string(count));
        for (std::size_t i = 0; i < count; i += 3)
            mesh.triangles.push_back({static_cast<unsigned>(i), static_cast<unsigned>(i + 1), static_cast<unsigned>(i + 2)});
    }
    if (n.has("normals")) {
        const Node normals = n.at("normals");
        normals.array_size(count, count, per_vertex.c_str());
        for (std::size_t i = 0; i < count; ++i) {
            const glm::vec3 v = normals.item(i).vec3();
            const float length = glm::length(v);
            if (!(length > 0.0f) || !std::isfinite(length)) normals.item(i).fail("expected a non-zero normal");
            mesh.normals.push_back(v / length);
        }
    } else {
        compute_normals(mesh);
    }
    Model model;
    model.source = "triangles";
    model.meshes.push_back(std::move(mesh));
    return model;
}

// One entry of "meshes": a built-in, a file or raw triangles, then the handout's mesh operations in the order they
// are written here: normals, fit, scale, rotate, translate; then the colour.
void parse_mesh(const Node& n, const FileSearch& files, Scene& scene) {
    n.expect_object({"builtin", "file", "triangles", "normals", "fit", "scale", "rotate", "translate", "color", "texture"});
    if (int{n.has("builtin")} + int{n.has("file")} + int{n.has("triangles")} != 1)
        n.fail("give exactly one of 'builtin', 'file' or 'triangles'");
    Model model;
    if (n.has("builtin")) model = builtin_mesh(n.at("builtin"));
    else if (n.has("triangles")) model = triangles_mesh(n.at("triangles"));
    else {
        model = load_model(files.find(n.at("file")));
    }
    Mesh mesh = flatten(model);
    // "normals": recompute them, area-weighted (docs/conventions.md) or as the handout's average of unit face normals.
    if (n.has("normals"))
        compute_normals(mesh, n.at("normals").choice(std::map<std::string, NormalWeighting>{
                                  {"area", NormalWeighting::Area}, {"unit_average", NormalWeighting::UnitAverage}}));
    if (n.has("fit") && n.at("fit").boolean()) auto_fit(mesh);
    if (n.has("scale")) {
        const Node s = n.at("scale");
        if (s.value().is_number()) apply_scale(mesh, s.number());
        else apply_scale(mesh, s.vec3());
    }
    if (n.has("rotate")) {
        const Node r = n.at("rotate");
        r.expect_object({"axis", "degrees"});
        apply_rotation(mesh, r.at("axis").vec3(), glm::radians(r.at("degrees").number()));
    }
    if (n.has("translate")) apply_translation(mesh, n.at("translate").vec3());
    if (n.has("color")) fill_color(mesh, n.at("color").color());
    int material = -1;
    if (mesh.material >= 0 && mesh.material < static_cast<int>(model.materials.size())) {
        Material copy = model.materials[static_cast<std::size_t>(mesh.material)];
        // The texture comes along, at its index in the scene's list.
        if (copy.base_color_texture >= 0 && copy.base_color_texture < static_cast<int>(model.textures.size())) {
            scene.model.textures.push_back(std::move(model.textures[static_cast<std::size_t>(copy.base_color_texture)]));
            copy.base_color_texture = static_cast<int>(scene.model.textures.size()) - 1;
        } else {
            copy.base_color_texture = -1;
        }
        scene.model.materials.push_back(std::move(copy));
        material = static_cast<int>(scene.model.materials.size()) - 1;
    }
    mesh.material = material;
    if (n.has("texture")) {
        const Node t = n.at("texture");
        TextureImage image = parse_texture(t, files);
        if (mesh.uvs.size() != mesh.positions.size()) t.fail("the mesh has no texture coordinates to map it with");
        if (mesh.material < 0) {
            scene.model.materials.push_back(Material{});
            mesh.material = static_cast<int>(scene.model.materials.size()) - 1;
        }
        scene.model.textures.push_back(std::move(image));
        scene.model.materials[static_cast<std::size_t>(mesh.material)].base_color_texture = static_cast<int>(scene.model.textures.size()) - 1;
    }
    for (std::string& w : model.warnings) scene.model.warnings.push_back(std::move(w));
    scene.model.meshes.push_back(std::move(mesh));
}

// A pose key's value: a list of 16 numbers (a 4x4 camera-to-world matrix, row by row) or 12 (its top three rows).
glm::mat4 pose_value(const Node& n) {
    n.array_size(12, 16, "16 numbers, a 4x4 camera-to-world matrix row by row, or 12, its top three rows");
    std::vector<float> numbers;
    for (std::size_t i = 0; i < n.value().size(); ++i) numbers.push_back(n.item(i).number());
    glm::mat4 pose;
    if (const std::string why = pose_from_numbers(numbers, pose); !why.empty()) n.fail(why);
    return pose;
}

void parse_camera(const Node& n, const FileSearch& files, Scene& scene) {
    CameraSettings& camera = scene.camera;
    n.expect_object({"orbit", "eye", "target", "up", "pose", "poses"});
    if (n.has("orbit") && n.has("eye")) n.fail("give either 'orbit' or 'eye', not both");
    if ((n.has("pose") || n.has("poses")) && (n.has("orbit") || n.has("eye") || n.has("target") || n.has("up")))
        n.fail("a pose places the camera: give 'pose' or 'poses' without 'orbit', 'eye', 'target' and 'up'");
    if (n.has("pose") && n.has("poses")) n.fail("give either 'pose' or 'poses', not both");
    if (n.has("pose")) scene.trajectory = {pose_value(n.at("pose"))};
    if (n.has("poses")) scene.trajectory = read_poses(files.find(n.at("poses")));
    if (!scene.trajectory.empty()) set_pose(camera, scene.trajectory.front());
    if (n.has("orbit")) {
        const Node o = n.at("orbit");
        o.array_size(3, 3, "[azimuth degrees, elevation degrees, distance]");
        camera.azimuth_deg = o.item(0).number();
        camera.elevation_deg = o.item(1).number_in(-90.0f, 90.0f);
        camera.distance = o.item(2).number_in(1e-6f, 1e9f);
    }
    if (n.has("eye")) camera.look_at_eye = n.at("eye").vec3();
    if (n.has("target")) camera.target = n.at("target").vec3();
    if (n.has("up")) camera.up = n.at("up").vec3();
}

void parse_projection(const Node& n, CameraSettings& camera) {
    n.expect_object({"fov", "near", "far", "orthographic", "height", "intrinsics"});
    if (n.has("intrinsics")) {
        const Node k = n.at("intrinsics");
        if (n.has("fov")) k.fail("intrinsics set the field of view: give 'fov' or 'intrinsics', not both");
        if (n.has("orthographic") && n.at("orthographic").boolean()) k.fail("intrinsics are a pinhole camera's: not orthographic");
        k.array_size(4, 4, "[fx, fy, cx, cy] in pixels");
        camera.intrinsics = Intrinsics{k.item(0).number_in(1e-6f, 1e9f), k.item(1).number_in(1e-6f, 1e9f), k.item(2).number(),
                                       k.item(3).number()};
    }
    if (n.has("fov")) camera.fov_deg = n.at("fov").number_in(0.01f, 179.0f);
    if (n.has("near")) camera.near_plane = n.at("near").number_in(1e-6f, 1e9f);
    if (n.has("far")) camera.far_plane = n.at("far").number_in(1e-6f, 1e30f);
    if (n.has("orthographic")) camera.perspective = !n.at("orthographic").boolean();
    if (n.has("height")) camera.ortho_height = n.at("height").number_in(1e-6f, 1e9f);
    if (!(camera.far_plane > camera.near_plane)) n.fail("far must be greater than near");
}

}  // namespace

std::filesystem::path FileSearch::find(const Node& key) const {
    if (!key.value().is_string() || key.value().get<std::string>().empty()) key.fail("expected a file path");
    const std::filesystem::path path = key.value().get<std::string>();
    if (path.is_absolute()) return path;  // a missing one is the loader's to report, by its own name
    std::error_code ec;
    if (std::filesystem::exists(scene_dir / path, ec)) return scene_dir / path;
    for (const auto& dir : data_dirs)
        if (std::filesystem::exists(dir / path, ec)) return dir / path;
    std::string where = "beside the scene";
    for (const auto& dir : data_dirs) where += ", in " + dir.string();
    key.fail("'" + path.string() + "' not found " + where +
             (data_dirs.empty() ? " (name the folder that holds it with --data DIR or RENDU_DATA)" : ""));
}

void parse_scene_3d(const Node& root, const FileSearch& files, Scene& scene) {
    RenderSettings& s = scene.settings;
    if (root.has("meshes")) {
        const Node meshes = root.at("meshes");
        if (!meshes.value().is_array()) meshes.fail("expected a list of meshes");
        for (std::size_t i = 0; i < meshes.value().size(); ++i) parse_mesh(meshes.item(i), files, scene);
    }
    // Top-level "fit" frames the whole model (all meshes together), after each mesh's own operations.
    if (root.has("fit") && root.at("fit").boolean()) auto_fit(scene.model);
    if (root.has("camera")) parse_camera(root.at("camera"), files, scene);
    if (root.has("projection")) parse_projection(root.at("projection"), scene.camera);
    if (root.has("light")) {
        const Node l = root.at("light");
        l.expect_object({"position", "space", "color"});
        if (l.has("position")) {
            s.light.headlight = false;
            s.light.position = l.at("position").vec3();
        }
        if (l.has("space")) s.light.view_space = l.at("space").choice(std::map<std::string, bool>{{"view", true}, {"world", false}});
        if (l.has("color")) s.light.color = l.at("color").color();
    }
    if (root.has("material")) {
        const Node m = root.at("material");
        m.expect_object({"ka", "kd", "ks", "shininess"});
        if (m.has("ka")) s.phong.ka = m.at("ka").number_in(0.0f, 1e3f);
        if (m.has("kd")) s.phong.kd = m.at("kd").number_in(0.0f, 1e3f);
        if (m.has("ks")) s.phong.ks = m.at("ks").number_in(0.0f, 1e3f);
        if (m.has("shininess")) s.phong.shininess = m.at("shininess").number_in(0.0f, 1e4f);
    }
    if (root.has("terms")) {
        const Node t = root.at("terms");
        t.expect_object({"ambient", "diffuse", "specular"});
        if (t.has("ambient")) s.terms.ambient = t.at("ambient").boolean();
        if (t.has("diffuse")) s.terms.diffuse = t.at("diffuse").boolean();
        if (t.has("specular")) s.terms.specular = t.at("specular").boolean();
    }
    if (root.has("shading")) s.shading = root.at("shading").choice(shading_names());
    if (root.has("view")) s.view = root.at("view").choice(view_names());
    if (root.has("rasterizer")) s.rasterizer = root.at("rasterizer").choice(rasterizer_names());
    if (root.has("cull")) s.cull_back = root.at("cull").choice(std::map<std::string, bool>{{"back", true}, {"none", false}});
    if (root.has("threads")) s.threads = root.at("threads").integer(0, 256);
    if (root.has("perspective_correct"))
        s.interpolation = root.at("perspective_correct").boolean() ? Interpolation::PerspectiveCorrect : Interpolation::Affine;
    if (root.has("depth_view"))
        s.depth_view = root.at("depth_view").choice(std::map<std::string, DepthView>{{"linear", DepthView::Linear}, {"handout", DepthView::Handout}});
    if (root.has("wireframe_color")) s.wireframe_color = root.at("wireframe_color").color();
    if (root.has("filter")) {
        s.filter = root.at("filter").choice(filter_names());
        s.override_filter = true;
    }
    if (root.has("srgb")) s.srgb = root.at("srgb").boolean();
    if (root.has("msaa")) {
        s.msaa = root.at("msaa").integer(1, 16);
        if (!raster::is_valid_sample_count(s.msaa)) root.at("msaa").fail("must be 1, 2, 4, 8 or 16");
    }
    if (root.has("sample_shading")) s.sample_shading = root.at("sample_shading").boolean();
    if (root.has("depth")) s.depth = root.at("depth").choice(depth_mode_names());
    if (root.has("infinite_far")) scene.camera.infinite_far = root.at("infinite_far").boolean();
    if (root.has("stats")) scene.print_stats = root.at("stats").boolean();
    if (root.has("aov")) {
        const Node list = root.at("aov");
        const std::size_t n = list.array_size(1, kAovNames.size(), "a list of buffer names, such as [\"depth\", \"mesh_id\"]");
        scene.aovs = {};
        for (std::size_t i = 0; i < n; ++i) {
            const Node item = list.item(i);
            const std::optional<Aov> aov = item.value().is_string() ? aov_from_name(item.value().get<std::string>()) : std::nullopt;
            if (!aov) item.fail("expected one of " + aov_name_list() + ", got " + item.value().dump());
            scene.aovs.add(*aov);
        }
    }
}

}  // namespace app
