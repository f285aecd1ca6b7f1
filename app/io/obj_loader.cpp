// A strict OBJ/MTL parser. Written here rather than on tinyobjloader, because what we need most is what it lacks
// (docs/conventions.md, "OBJ loader"): line numbers on every error, nan/inf kept as such (it reads them as 0),
// range checks on negative indices, failure on empty or binary files, and ear clipping in the polygon's plane for
// concave faces.
// Policy: bad syntax and position indices out of range are errors; faces touching non-finite vertices are dropped
// with a warning; vt/vn indices out of range are warnings and the corner goes without (see obj_loader.h).
#include "app/io/obj_loader.h"

#include "app/io/image_io.h"
#include "app/io/model_files.h"
#include "app/io/obj_polygons.h"
#include "app/scene/error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace fs = std::filesystem;

namespace app {

namespace {

// [SECTION] Text helpers

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::vector<std::string_view> split_tokens(std::string_view line) {
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_space(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !is_space(line[i])) ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
    }
    return tokens;
}

std::string join(const std::vector<std::string_view>& tokens, std::size_t first) {
    std::string out;
    for (std::size_t i = first; i < tokens.size(); ++i) {
        if (!out.empty()) out += ' ';
        out += tokens[i];
    }
    return out;
}

std::string quote_token(std::string_view token, std::size_t max = 40) {
    // Binary junk must not break the one-line message.
    std::string out = "'";
    for (char c : token.substr(0, max)) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
    if (token.size() > max) out += "...";
    return out + "'";
}

// from_chars handles "nan" and "inf" as strtod does and never looks at the locale. An exponent beyond the double
// range is not an error in OBJ files we have seen (1e999 means infinity): strtod gives the saturated value.
bool parse_double(std::string_view token, double& value) {
    const char* end = token.data() + token.size();
    const auto result = std::from_chars(token.data(), end, value);
    if (result.ptr != end) return false;
    if (result.ec == std::errc::result_out_of_range) {
        const std::string copy(token);
        value = std::strtod(copy.c_str(), nullptr);
        return true;
    }
    return result.ec == std::errc{};
}

float narrow(double d) {
    constexpr double kMax = std::numeric_limits<float>::max();
    if (d > kMax) return std::numeric_limits<float>::infinity();
    if (d < -kMax) return -std::numeric_limits<float>::infinity();
    return static_cast<float>(d);
}

bool parse_int(std::string_view token, long long& value) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const char* end = token.data() + token.size();
    const auto result = std::from_chars(token.data(), end, value);
    return result.ec == std::errc{} && result.ptr == end && !token.empty();
}

std::string read_text_file(const fs::path& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw InputError(path.string() + ": is a directory, not a file");
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path.string() + ": cannot open: " + std::strerror(errno));
    std::ostringstream content;
    content << file.rdbuf();
    return content.str();
}

// Splits text into logical lines: LF or CRLF endings, a trailing backslash continues the line, '#' starts a
// comment. Calls f(line_number, tokens) for each non-empty line.
template <class F>
void for_each_statement(std::string_view text, F&& f) {
    std::size_t pos = 0;
    int line_number = 0;
    std::string joined;
    while (pos < text.size()) {
        ++line_number;
        const int first_line = line_number;
        std::size_t eol = text.find('\n', pos);
        if (eol == std::string_view::npos) eol = text.size();
        std::string_view line = text.substr(pos, eol - pos);
        pos = eol + 1;
        while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
        if (!line.empty() && line.back() == '\\') {
            joined.assign(line.substr(0, line.size() - 1));
            while (pos < text.size()) {
                ++line_number;
                eol = text.find('\n', pos);
                if (eol == std::string_view::npos) eol = text.size();
                std::string_view next = text.substr(pos, eol - pos);
                pos = eol + 1;
                while (!next.empty() && is_space(next.back())) next.remove_suffix(1);
                const bool more = !next.empty() && next.back() == '\\';
                joined += ' ';
                joined += more ? next.substr(0, next.size() - 1) : next;
                if (!more) break;
            }
            line = joined;
        }
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        const auto tokens = split_tokens(line);
        if (!tokens.empty()) f(first_line, tokens);
    }
}

void reject_binary(std::string_view text, const std::string& name) {
    const std::size_t nul = text.find('\0');
    if (nul == std::string_view::npos) return;
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
    throw InputError(name + ":" + std::to_string(line) + ": binary data (a NUL byte): not an OBJ text file");
}

raster::Image<raster::Rgba8> to_rgba(const Rgb8Image& rgb) {
    raster::Image<raster::Rgba8> image(rgb.width, rgb.height);
    for (std::size_t i = 0; i < image.size(); ++i)
        image.data()[i] = {rgb.rgb[3 * i], rgb.rgb[3 * i + 1], rgb.rgb[3 * i + 2], 255};
    return image;
}

// [SECTION] The parser

constexpr std::int32_t kNone = -1;

// One face corner: 0-based indices into the file's v, vt, vn lists (kNone when absent).
struct Corner {
    std::int32_t v = kNone, vt = kNone, vn = kNone;
    friend bool operator==(const Corner&, const Corner&) = default;
};
struct CornerHash {
    std::size_t operator()(const Corner& c) const {
        std::uint64_t h = static_cast<std::uint32_t>(c.v);
        h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(c.vt);
        h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(c.vn);
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

struct MeshBuilder {
    Mesh mesh;
    std::unordered_map<Corner, std::uint32_t, CornerHash> vertex_of;
    std::size_t corners = 0, corners_with_uv = 0, corners_with_normal = 0;
    bool all_colored = true;
};

class ObjParser {
public:
    ObjParser(std::string name, fs::path base_dir, const LoadOptions& options)
        : name_(std::move(name)), base_dir_(std::move(base_dir)), options_(options),
          bad_vt_(model_.warnings, options.max_warnings_per_kind), bad_vn_(model_.warnings, options.max_warnings_per_kind),
          unknown_(model_.warnings, options.max_warnings_per_kind),
          non_finite_attribute_(model_.warnings, options.max_warnings_per_kind) {
        model_.source = name_;
    }

    Model parse(std::string_view text) {
        reject_binary(text, name_);
        for_each_statement(text, [&](int line, const std::vector<std::string_view>& tokens) { statement(line, tokens); });
        return finish();
    }

private:
    [[noreturn]] void fail(int line, const std::string& what) const {
        throw InputError(name_ + ":" + std::to_string(line) + ": " + what);
    }
    std::string where(int line) const { return name_ + ":" + std::to_string(line) + ": "; }

    double number(int line, const std::vector<std::string_view>& tokens, std::size_t i) const {
        double value = 0.0;
        if (!parse_double(tokens[i], value))
            fail(line, "bad number " + quote_token(tokens[i]) + " in '" + std::string(tokens[0]) + "' statement");
        return value;
    }

    void statement(int line, const std::vector<std::string_view>& t) {
        const std::string_view key = t[0];
        if (key == "v") vertex(line, t);
        else if (key == "vt") texcoord(line, t);
        else if (key == "vn") normal(line, t);
        else if (key == "f") face(line, t);
        else if (key == "l") polyline(line, t);
        else if (key == "p") point_list(line, t);
        else if (key == "o") { object_ = join(t, 1); }
        else if (key == "g") { group_ = join(t, 1); }
        else if (key == "usemtl") { material_ = t.size() > 1 ? material_index(join(t, 1), line) : -1; }
        else if (key == "mtllib") mtllib(line, t);
        else if (key == "s" || key == "mg" || key == "lod" || key == "usemap" || key == "maplib" || key == "shadow_obj" ||
                 key == "trace_obj" || key == "bevel" || key == "c_interp" || key == "d_interp" || key == "ctech" ||
                 key == "stech" || key == "t") {
            // Valid OBJ with no effect on a triangle rasterizer (smoothing groups, LOD, subdivision tags).
        } else if (key == "vp" || key == "cstype" || key == "deg" || key == "bmat" || key == "step" || key == "curv" ||
                   key == "curv2" || key == "surf" || key == "parm" || key == "trim" || key == "hole" || key == "scrv" ||
                   key == "sp" || key == "end" || key == "con") {
            if (!free_form_warned_) model_.warnings.push_back(where(line) + "free-form curves and surfaces are not supported; ignored");
            free_form_warned_ = true;
        } else {
            unknown_.add(where(line) + "unknown statement " + quote_token(key) + " ignored");
        }
    }

    void vertex(int line, const std::vector<std::string_view>& t) {
        const std::size_t count = t.size() - 1;
        if (count != 3 && count != 4 && count != 6)
            fail(line, "'v' needs x y z (optionally w, or r g b), got " + std::to_string(count) + " values");
        glm::dvec3 p(number(line, t, 1), number(line, t, 2), number(line, t, 3));
        if (count == 4) number(line, t, 4);  // w: rational curves only; checked, then unused
        const glm::vec3 pf(narrow(p.x), narrow(p.y), narrow(p.z));
        positions_.push_back(pf);
        if (!std::isfinite(pf.x) || !std::isfinite(pf.y) || !std::isfinite(pf.z)) {
            if (non_finite_vertices_++ == 0) first_non_finite_line_ = line;
        }
        if (count == 6) {
            colors_.resize(positions_.size() - 1, glm::vec3(1.0f));
            colors_.push_back({narrow(number(line, t, 4)), narrow(number(line, t, 5)), narrow(number(line, t, 6))});
            colored_.resize(positions_.size(), false);
            colored_.back() = true;
        }
    }

    void texcoord(int line, const std::vector<std::string_view>& t) {
        const std::size_t count = t.size() - 1;
        if (count < 1 || count > 3) fail(line, "'vt' needs u [v [w]], got " + std::to_string(count) + " values");
        glm::vec2 uv(narrow(number(line, t, 1)), count >= 2 ? narrow(number(line, t, 2)) : 0.0f);
        if (count == 3) number(line, t, 3);
        if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
            non_finite_attribute_.add(where(line) + "non-finite texture coordinate; corners using it get (0, 0)");
            uv = glm::vec2(0.0f);
        }
        uvs_.push_back(uv);
    }

    void normal(int line, const std::vector<std::string_view>& t) {
        if (t.size() != 4) fail(line, "'vn' needs x y z, got " + std::to_string(t.size() - 1) + " values");
        const glm::vec3 n(narrow(number(line, t, 1)), narrow(number(line, t, 2)), narrow(number(line, t, 3)));
        const float len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
        if (!(len > 0.0f) || !std::isfinite(len)) {
            non_finite_attribute_.add(where(line) + "zero or non-finite normal; corners using it go without a normal");
            normals_.push_back(glm::vec3(NAN));
        } else {
            normals_.push_back(n / len);
        }
    }

    // Resolves a 1-based or negative (relative) OBJ index against `count` elements defined so far.
    static bool resolve(long long index, std::size_t count, std::int32_t& out) {
        const long long n = static_cast<long long>(count);
        if (index > 0 && index <= n) out = static_cast<std::int32_t>(index - 1);
        else if (index < 0 && -index <= n) out = static_cast<std::int32_t>(n + index);
        else return false;
        return true;
    }

    std::string range_text(long long index, std::size_t count, const char* what) const {
        if (count == 0) return std::string(what) + " index " + std::to_string(index) + " out of range: no '" +
                               (what[0] == 'f' ? std::string("v") : std::string(what)) + "' defined before this line";
        const std::string n = std::to_string(count);
        return std::string(what) + " index " + std::to_string(index) + " out of range " + (index < 0 ? "-" + n + "..-1" : "1.." + n);
    }

    Corner corner(int line, std::string_view token, bool allow_normal) {
        std::string_view parts[3];
        std::size_t part_count = 0;
        std::size_t start = 0;
        while (true) {
            const std::size_t slash = token.find('/', start);
            if (part_count == 3) fail(line, "bad vertex " + quote_token(token) + ": more than v/vt/vn");
            parts[part_count++] = token.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
            if (slash == std::string_view::npos) break;
            start = slash + 1;
        }
        // Allowed shapes: v, v/vt, v//vn, v/vt/vn.
        const bool ok = !parts[0].empty() && (part_count == 1 || (part_count == 2 && !parts[1].empty()) ||
                                              (part_count == 3 && !parts[2].empty()));
        if (!ok) fail(line, "bad vertex " + quote_token(token) + " (expected v, v/vt, v//vn or v/vt/vn)");
        if (part_count == 3 && !allow_normal) fail(line, "bad vertex " + quote_token(token) + ": a line vertex has no normal");
        Corner c;
        long long index = 0;
        if (!parse_int(parts[0], index)) fail(line, "bad index " + quote_token(parts[0]) + " in " + quote_token(token));
        if (!resolve(index, positions_.size(), c.v)) fail(line, range_text(index, positions_.size(), "face"));
        if (part_count >= 2 && !parts[1].empty()) {
            if (!parse_int(parts[1], index)) fail(line, "bad index " + quote_token(parts[1]) + " in " + quote_token(token));
            if (!resolve(index, uvs_.size(), c.vt)) bad_vt_.add(where(line) + range_text(index, uvs_.size(), "vt") + "; corner has no uv");
        }
        if (part_count == 3) {
            if (!parse_int(parts[2], index)) fail(line, "bad index " + quote_token(parts[2]) + " in " + quote_token(token));
            if (!resolve(index, normals_.size(), c.vn)) bad_vn_.add(where(line) + range_text(index, normals_.size(), "vn") + "; corner has no normal");
            else if (!std::isfinite(normals_[static_cast<std::size_t>(c.vn)].x)) c.vn = kNone;
        }
        return c;
    }

    bool finite_position(std::int32_t v) const {
        const glm::vec3& p = positions_[static_cast<std::size_t>(v)];
        return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    }

    MeshBuilder& builder() {
        const auto key = std::make_tuple(object_, group_, material_);
        auto [it, inserted] = builder_of_.try_emplace(key, builders_.size());
        if (inserted) {
            builders_.emplace_back();
            Mesh& mesh = builders_.back().mesh;
            mesh.name = object_.empty() && group_.empty() ? "default" : object_.empty() ? group_ : group_.empty() ? object_ : object_ + "/" + group_;
            mesh.material = material_;
        }
        return builders_[it->second];
    }

    std::uint32_t vertex_index(MeshBuilder& b, const Corner& c) {
        ++b.corners;
        if (c.vt != kNone) ++b.corners_with_uv;
        if (c.vn != kNone) ++b.corners_with_normal;
        const auto [it, inserted] = b.vertex_of.try_emplace(c, static_cast<std::uint32_t>(b.mesh.positions.size()));
        if (inserted) {
            const auto v = static_cast<std::size_t>(c.v);
            b.mesh.positions.push_back(positions_[v]);
            b.mesh.uvs.push_back(c.vt != kNone ? uvs_[static_cast<std::size_t>(c.vt)] : glm::vec2(0.0f));
            b.mesh.normals.push_back(c.vn != kNone ? normals_[static_cast<std::size_t>(c.vn)] : glm::vec3(0.0f));
            const bool colored = v < colored_.size() && colored_[v];
            b.mesh.colors.push_back(colored ? colors_[v] : glm::vec3(1.0f));
            b.all_colored = b.all_colored && colored;
        }
        return it->second;
    }

    void face(int line, const std::vector<std::string_view>& t) {
        if (t.size() < 4) fail(line, "face with " + std::to_string(t.size() - 1) + " vertices (needs at least 3)");
        corners_.clear();
        for (std::size_t i = 1; i < t.size(); ++i) corners_.push_back(corner(line, t[i], true));
        for (const Corner& c : corners_)
            if (!finite_position(c.v)) {
                if (dropped_faces_++ == 0) first_dropped_line_ = line;
                return;
            }
        MeshBuilder& b = builder();
        polygon_.clear();
        for (const Corner& c : corners_) polygon_.push_back(positions_[static_cast<std::size_t>(c.v)]);
        for (const glm::uvec3& tri : triangulate_polygon(polygon_))
            b.mesh.triangles.push_back({vertex_index(b, corners_[tri.x]), vertex_index(b, corners_[tri.y]),
                                        vertex_index(b, corners_[tri.z])});
    }

    void polyline(int line, const std::vector<std::string_view>& t) {
        if (t.size() < 3) fail(line, "line with " + std::to_string(t.size() - 1) + " vertices (needs at least 2)");
        corners_.clear();
        for (std::size_t i = 1; i < t.size(); ++i) corners_.push_back(corner(line, t[i], false));
        MeshBuilder& b = builder();
        for (std::size_t i = 0; i + 1 < corners_.size(); ++i) {
            if (!finite_position(corners_[i].v) || !finite_position(corners_[i + 1].v)) {
                if (dropped_faces_++ == 0) first_dropped_line_ = line;
                continue;
            }
            b.mesh.lines.push_back({vertex_index(b, corners_[i]), vertex_index(b, corners_[i + 1])});
        }
    }

    void point_list(int line, const std::vector<std::string_view>& t) {
        if (t.size() < 2) fail(line, "'p' without vertices");
        MeshBuilder& b = builder();
        for (std::size_t i = 1; i < t.size(); ++i) {
            const Corner c = corner(line, t[i], false);
            if (!finite_position(c.v)) {
                if (dropped_faces_++ == 0) first_dropped_line_ = line;
                continue;
            }
            b.mesh.points.push_back(vertex_index(b, c));
        }
    }

    // [SECTION] Materials

    int material_index(const std::string& name, int line) {
        if (const auto it = material_of_.find(name); it != material_of_.end()) return it->second;
        // Used before (or without) its definition: a white placeholder that a later mtllib may still fill in.
        Material m;
        m.name = name;
        model_.materials.push_back(m);
        const int index = static_cast<int>(model_.materials.size() - 1);
        material_of_[name] = index;
        undefined_materials_[name] = line;
        return index;
    }

    void mtllib(int line, const std::vector<std::string_view>& t) {
        if (t.size() < 2) fail(line, "'mtllib' without a file name");
        // A name with spaces is one file if it exists as such; otherwise each token is a file.
        std::vector<std::string> files;
        const std::string whole = join(t, 1);
        std::error_code ec;
        if (t.size() > 2 && fs::exists(base_dir_ / whole, ec)) files.push_back(whole);
        else
            for (std::size_t i = 1; i < t.size(); ++i) files.emplace_back(t[i]);
        for (std::string file : files) {
            if (const std::optional<std::string> why = model_file_refusal(file)) fail(line, "material library " + quote_token(file, file.size()) + " " + *why);
            std::replace(file.begin(), file.end(), '\\', '/');
            const fs::path path = base_dir_ / file;
            if (!fs::is_regular_file(path, ec)) {
                model_.warnings.push_back(where(line) + "material library " + quote_token(file) + " not found (" + path.string() +
                                          "); its materials stay white");
                continue;
            }
            parse_mtl(path);
        }
    }

    void parse_mtl(const fs::path& path) {
        const std::string text = read_text_file(path);
        const std::string mtl_name = path.string();
        reject_binary(text, mtl_name);
        int current = -1;
        for_each_statement(text, [&](int line, const std::vector<std::string_view>& t) {
            const auto mtl_fail = [&](const std::string& what) {
                throw InputError(mtl_name + ":" + std::to_string(line) + ": " + what);
            };
            const auto value = [&](std::size_t i) {
                double d = 0.0;
                if (i >= t.size() || !parse_double(t[i], d) || !std::isfinite(d))
                    mtl_fail("bad number " + (i < t.size() ? quote_token(t[i]) : std::string("(missing)")) + " in '" + std::string(t[0]) + "'");
                return static_cast<float>(d);
            };
            if (t[0] == "newmtl") {
                if (t.size() < 2) mtl_fail("'newmtl' without a name");
                const std::string name = join(t, 1);
                const auto it = material_of_.find(name);
                if (it != material_of_.end()) {
                    current = it->second;
                    undefined_materials_.erase(name);
                } else {
                    Material m;
                    m.name = name;
                    model_.materials.push_back(m);
                    current = static_cast<int>(model_.materials.size() - 1);
                    material_of_[name] = current;
                }
                return;
            }
            if (t[0] != "Kd" && t[0] != "map_Kd" && t[0] != "d") return;  // Ka, Ks, Ns, illum...: not used by rendu
            if (current < 0) mtl_fail("'" + std::string(t[0]) + "' before any 'newmtl'");
            Material& m = model_.materials[static_cast<std::size_t>(current)];
            if (t[0] == "Kd") {
                if (t.size() == 2) m.base_color = raster::Color(value(1));
                else if (t.size() == 4) m.base_color = {value(1), value(2), value(3)};
                else mtl_fail("'Kd' needs r g b");
            } else if (t[0] == "d") {
                m.opacity = value(t.size() > 2 && t[1] == "-halo" ? 2 : 1);
            } else {
                texture_map(m, t, mtl_fail, value, path.parent_path(), mtl_name, line);
            }
        });
    }

    // map_Kd [-options] file: -o and -s become the uv transform, -clamp on clamps; the other options are skipped.
    template <class Fail, class Value>
    void texture_map(Material& m, const std::vector<std::string_view>& t, Fail&& mtl_fail, Value&& value,
                     const fs::path& mtl_dir, const std::string& mtl_name, int line) {
        std::size_t i = 1;
        const auto numbers_after = [&](std::size_t at, std::size_t max_count) {
            std::size_t n = 0;
            double d = 0.0;
            while (n < max_count && at + n < t.size() && parse_double(t[at + n], d)) ++n;
            return n;
        };
        while (i < t.size() && t[i].size() > 1 && t[i][0] == '-') {
            const std::string_view option = t[i];
            if (option == "-o" || option == "-s" || option == "-t") {
                const std::size_t n = numbers_after(i + 1, 3);
                if (n == 0) mtl_fail("'" + std::string(option) + "' needs numbers");
                if (option == "-o") m.uv_offset = {value(i + 1), n >= 2 ? value(i + 2) : 0.0f};
                if (option == "-s") m.uv_scale = {value(i + 1), n >= 2 ? value(i + 2) : 1.0f};
                i += 1 + n;
            } else if (option == "-clamp") {
                if (i + 1 < t.size() && t[i + 1] == "on") m.wrap_s = m.wrap_t = Wrap::ClampToEdge;
                i += 2;
            } else if (option == "-mm") {
                i += 3;
            } else if (option == "-blendu" || option == "-blendv" || option == "-cc" || option == "-bm" ||
                       option == "-boost" || option == "-texres" || option == "-imfchan" || option == "-type") {
                i += 2;
            } else {
                mtl_fail("unknown texture option " + quote_token(option));
            }
        }
        if (i >= t.size()) mtl_fail("'map_Kd' without a file name");
        std::string file = join(t, i);
        if (const std::optional<std::string> why = model_file_refusal(file)) mtl_fail("texture " + quote_token(file, file.size()) + " " + *why);
        std::replace(file.begin(), file.end(), '\\', '/');
        if (!options_.textures) return;
        const fs::path path = mtl_dir / file;
        const std::string key = path.lexically_normal().string();
        if (const auto it = texture_of_.find(key); it != texture_of_.end()) {
            m.base_color_texture = it->second;
            return;
        }
        TextureImage texture;
        texture.source = path.string();
        try {
            texture.texels = to_rgba(read_image(path));
        } catch (const InputError& e) {
            model_.warnings.push_back(mtl_name + ":" + std::to_string(line) + ": texture not loaded (" + e.what() +
                                      "); showing a checker instead");
            texture.texels = missing_texture_image();
        }
        model_.textures.push_back(std::move(texture));
        m.base_color_texture = static_cast<int>(model_.textures.size() - 1);
        texture_of_[key] = m.base_color_texture;
    }

    // [SECTION] Finishing

    Model finish() {
        for (MeshBuilder& b : builders_) {
            Mesh& mesh = b.mesh;
            if (mesh.triangles.empty() && mesh.lines.empty() && mesh.points.empty()) continue;
            if (b.corners_with_uv == 0 || !options_.uvs) mesh.uvs.clear();
            else if (b.corners_with_uv < b.corners)
                model_.warnings.push_back(name_ + ": mesh '" + mesh.name + "': " + std::to_string(b.corners - b.corners_with_uv) +
                                          " of " + std::to_string(b.corners) + " corners have no texture coordinate; they get (0, 0)");
            if (b.corners_with_normal < b.corners || !options_.normals) {
                if (b.corners_with_normal > 0 && options_.normals)
                    model_.warnings.push_back(name_ + ": mesh '" + mesh.name + "': " +
                                              std::to_string(b.corners - b.corners_with_normal) + " of " + std::to_string(b.corners) +
                                              " corners have no normal; the mesh's normals are dropped (compute them)");
                mesh.normals.clear();
            }
            if (!b.all_colored || !options_.colors) mesh.colors.clear();
            model_.meshes.push_back(std::move(mesh));
        }
        bad_vt_.flush();
        bad_vn_.flush();
        unknown_.flush();
        non_finite_attribute_.flush();
        if (non_finite_vertices_ > 0)
            model_.warnings.push_back(name_ + ":" + std::to_string(first_non_finite_line_) + ": " +
                                      std::to_string(non_finite_vertices_) + " vertices with NaN or infinite coordinates; " +
                                      std::to_string(dropped_faces_) + " faces, lines or points using them dropped");
        for (const auto& [material, line] : undefined_materials_)
            model_.warnings.push_back(name_ + ":" + std::to_string(line) + ": material '" + material +
                                      "' is not defined in any material library; it stays white");
        if (model_.meshes.empty()) {
            if (dropped_faces_ > 0)
                throw InputError(name_ + ": no geometry left: every face uses a vertex with NaN or infinite coordinates (first at line " +
                                 std::to_string(first_dropped_line_) + ")");
            throw InputError(name_ + ": no geometry (no faces, lines or points)");
        }
        return std::move(model_);
    }

    std::string name_;
    fs::path base_dir_;
    LoadOptions options_;
    Model model_;

    std::vector<glm::vec3> positions_, normals_, colors_;
    std::vector<bool> colored_;
    std::vector<glm::vec2> uvs_;
    std::string object_, group_;
    int material_ = -1;
    std::map<std::tuple<std::string, std::string, int>, std::size_t> builder_of_;
    std::vector<MeshBuilder> builders_;
    std::map<std::string, int> material_of_;
    std::map<std::string, int> undefined_materials_;  // name -> line of first use
    std::map<std::string, int> texture_of_;

    std::vector<Corner> corners_;      // scratch, reused by every face
    std::vector<glm::vec3> polygon_;   // scratch

    WarningLimiter bad_vt_, bad_vn_, unknown_, non_finite_attribute_;
    std::size_t non_finite_vertices_ = 0, dropped_faces_ = 0;
    int first_non_finite_line_ = 0, first_dropped_line_ = 0;
    bool free_form_warned_ = false;
};

}  // namespace

Model parse_obj(std::string_view text, const std::string& name, const fs::path& base_dir, const LoadOptions& options) {
    return ObjParser(name, base_dir, options).parse(text);
}

Model load_obj(const fs::path& path, const LoadOptions& options) {
    const std::string text = read_text_file(path);
    return parse_obj(text, path.string(), model_folder(path), options);
}

}  // namespace app
