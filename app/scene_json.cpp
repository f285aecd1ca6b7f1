#include "app/scene_json.h"

#include "app/error.h"
#include "raster/bresenham.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace app {
namespace {

using nlohmann::json;

// A JSON value with the key path that led to it, so that every error says where it is.
class Node {
public:
    Node(const json& value, std::string path, const std::string& file) : value_(value), path_(std::move(path)), file_(file) {}

    [[noreturn]] void fail(const std::string& problem) const {
        throw InputError(file_ + ": " + (path_.empty() ? "" : path_ + ": ") + problem);
    }
    const json& value() const { return value_; }
    bool has(const char* key) const { return value_.contains(key); }

    Node at(const char* key) const {
        if (!value_.contains(key)) fail(std::string("missing key '") + key + "'");
        return child(key);
    }
    Node child(const char* key) const { return {value_.at(key), path_.empty() ? key : path_ + "." + key, file_}; }
    Node item(std::size_t i) const { return {value_.at(i), path_ + "[" + std::to_string(i) + "]", file_}; }

    void expect_object(std::initializer_list<const char*> allowed) const {
        if (!value_.is_object()) fail("expected an object");
        const std::set<std::string> names(allowed.begin(), allowed.end());
        for (const auto& [key, ignored] : value_.items())
            if (!names.count(key)) fail("unknown key '" + key + "'");
    }
    std::size_t array_size(std::size_t min, std::size_t max, const char* what) const {
        if (!value_.is_array() || value_.size() < min || value_.size() > max) fail(std::string("expected ") + what);
        return value_.size();
    }
    float number() const {
        if (!value_.is_number()) fail("expected a number");
        const double v = value_.get<double>();
        if (!std::isfinite(v) || std::abs(v) > 3.0e38) fail("number out of range");
        return static_cast<float>(v);
    }
    int integer(long lo, long hi) const {
        if (!value_.is_number()) fail("expected an integer");
        const double v = value_.get<double>();
        if (v != std::floor(v)) fail("expected an integer, got " + value_.dump());
        if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
            fail(value_.dump() + " outside " + std::to_string(lo) + ".." + std::to_string(hi));
        return static_cast<int>(v);
    }
    raster::Color color() const {
        array_size(3, 3, "a colour [r, g, b]");
        return {item(0).number(), item(1).number(), item(2).number()};
    }
    glm::ivec2 pixel() const {
        array_size(2, 2, "a point [x, y] in pixels");
        constexpr long m = raster::kMaxClassicCoordinate;
        return {item(0).integer(-m, m), item(1).integer(-m, m)};
    }
    std::array<glm::ivec2, 3> three_pixels() const {
        array_size(3, 3, "3 points [[x, y], [x, y], [x, y]]");
        return {item(0).pixel(), item(1).pixel(), item(2).pixel()};
    }

private:
    const json& value_;
    std::string path_;
    const std::string& file_;
};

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

WireframeDraw parse_wireframe(const Node& n) {
    n.expect_object({"p", "c"});
    return {n.at("p").three_pixels(), n.at("c").color()};
}

TriangleDraw parse_triangle(const Node& n) {
    n.expect_object({"p", "c", "z"});
    TriangleDraw d{n.at("p").three_pixels(), {}, {}};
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

Scene parse_scene(std::string_view text, const std::string& name) {
    json document;
    try {
        document = json::parse(text);
    } catch (const json::parse_error& e) {
        std::string message = e.what();
        if (const auto colon = message.find("] "); colon != std::string::npos) message = message.substr(colon + 2);
        throw InputError(name + ": " + message);
    }
    const Node root(document, "", name);
    root.expect_object({"size", "background", "draw"});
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
    return scene;
}

Scene load_scene(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path.string() + ": cannot open");
    std::ostringstream text;
    text << file.rdbuf();
    return parse_scene(text.str(), path.string());
}

}  // namespace app
