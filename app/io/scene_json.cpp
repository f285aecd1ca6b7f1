#include "app/io/scene_json.h"

#include "app/io/json_node.h"
#include "app/io/scene_3d_json.h"
#include "app/scene/error.h"
#include "raster/bresenham.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace app {
namespace {

using nlohmann::json;

PointDraw parse_point(const Node& n) {
    n.expect_object({"p", "c", "z"});
    PointDraw d{n.at("p").pixel(), n.at("c").color(), {}};
    if (n.has("z")) d.z = n.at("z").number();
    return d;
}

LineDraw parse_line(const Node& n) {
    n.expect_object({"p0", "p1", "c0", "c1", "c", "z0", "z1"});
    if (n.has("c") && (n.has("c0") || n.has("c1"))) n.fail("give either 'c' or 'c0' (and 'c1'), not both");
    LineDraw d{n.at("p0").pixel(), n.at("p1").pixel(), {}, {}, {}};
    d.c0 = n.has("c") ? n.at("c").color() : n.at("c0").color();
    d.c1 = n.has("c1") ? n.at("c1").color() : d.c0;
    if (n.has("z0") != n.has("z1")) n.fail("give both 'z0' and 'z1', or neither");
    if (n.has("z0")) d.z = std::array<float, 2>{n.at("z0").number(), n.at("z1").number()};
    return d;
}

std::optional<std::array<float, 3>> parse_values(const Node& n) {
    if (!n.has("values")) return std::nullopt;
    const Node v = n.at("values");
    v.array_size(3, 3, "3 values [v0, v1, v2]");
    return std::array<float, 3>{v.item(0).number(), v.item(1).number(), v.item(2).number()};
}

WireframeDraw parse_wireframe(const Node& n) {
    n.expect_object({"p", "c", "values"});
    return {n.at("p").three_pixels(), n.at("c").color(), parse_values(n)};
}

TriangleDraw parse_triangle(const Node& n) {
    n.expect_object({"p", "c", "z", "values"});
    TriangleDraw d{n.at("p").three_pixels(), {}, {}, parse_values(n)};
    const Node c = n.at("c");
    if (c.value().is_array() && !c.value().empty() && c.value()[0].is_array()) {
        c.array_size(3, 3, "one colour [r, g, b] or three");
        d.c = {c.item(0).color(), c.item(1).color(), c.item(2).color()};
    } else {
        const raster::Color one = c.color();
        d.c = {one, one, one};
    }
    if (n.has("z")) {
        const Node z = n.at("z");
        z.array_size(3, 3, "3 depths [z0, z1, z2]");
        d.z = std::array<float, 3>{z.item(0).number(), z.item(1).number(), z.item(2).number()};
    }
    return d;
}

Draw2D parse_draw(const Node& n) {
    if (!n.value().is_object() || n.value().size() != 1)
        n.fail("expected an object with one key: point, line, wireframe or triangle");
    const std::string kind = n.value().begin().key();
    if (kind == "point") return parse_point(n.child("point"));
    if (kind == "line") return parse_line(n.child("line"));
    if (kind == "wireframe") return parse_wireframe(n.child("wireframe"));
    if (kind == "triangle") return parse_triangle(n.child("triangle"));
    n.fail("unknown primitive '" + kind + "' (expected point, line, wireframe or triangle)");
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& name, const std::vector<std::filesystem::path>& data_dirs) {
    json document;
    try {
        document = json::parse(text);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for a number past a double ("1e400")
        std::string message = e.what();
        if (const auto colon = message.find("] "); colon != std::string::npos) message = message.substr(colon + 2);
        throw InputError(name + ": " + message);
    }
    const Node root(document, "", name);
    root.expect_object({"size", "background", "draw", "meshes", "camera", "projection", "light", "material", "shading", "view",
                        "rasterizer", "cull", "threads", "terms", "perspective_correct", "depth_view", "fit", "wireframe_color", "filter", "srgb", "stats", "aov", "msaa", "sample_shading", "depth", "infinite_far"});
    Scene scene;
    scene.name = name;
    if (root.has("size")) {
        const Node size = root.at("size");
        size.array_size(2, 2, "a size [width, height]");
        scene.width = size.item(0).integer(1, kMaxImageSide);
        scene.height = size.item(1).integer(1, kMaxImageSide);
    }
    if (root.has("background")) scene.background = root.at("background").color();
    if (root.has("draw")) {
        const Node draws = root.at("draw");
        if (!draws.value().is_array()) draws.fail("expected a list of primitives");
        for (std::size_t i = 0; i < draws.value().size(); ++i) scene.draws.push_back(parse_draw(draws.item(i)));
    }
    parse_scene_3d(root, FileSearch{std::filesystem::path(name).parent_path(), data_dirs}, scene);
    return scene;
}

Scene load_scene(const std::filesystem::path& path, const std::vector<std::filesystem::path>& data_dirs) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path.string() + ": cannot open");
    std::ostringstream text;
    text << file.rdbuf();
    return parse_scene(text.str(), path.string(), data_dirs);
}

}  // namespace app
