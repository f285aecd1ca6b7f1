// Mesh operations and procedural meshes. Sums and fits run in double: models arrive with coordinates from 1e-40 to
// 3e38 (the bad/ corpus), where float cross products overflow or vanish.
#include "app/mesh_ops.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unordered_map>

namespace app {

namespace {

bool is_finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

glm::dvec3 to_double(const glm::vec3& p) { return glm::dvec3(p); }

// double -> float without undefined behaviour for values beyond the float range (they become +-inf).
float to_float(double d) {
    constexpr double kMax = std::numeric_limits<float>::max();
    if (d > kMax) return std::numeric_limits<float>::infinity();
    if (d < -kMax) return -std::numeric_limits<float>::infinity();
    return static_cast<float>(d);
}
glm::vec3 to_float(const glm::dvec3& d) { return {to_float(d.x), to_float(d.y), to_float(d.z)}; }

struct PositionKey {
    std::array<std::uint32_t, 3> bits;
    friend bool operator==(const PositionKey&, const PositionKey&) = default;
};
struct PositionKeyHash {
    std::size_t operator()(const PositionKey& k) const {
        std::uint64_t h = 0xcbf29ce484222325ull;
        for (std::uint32_t b : k.bits) h = (h ^ b) * 0x100000001b3ull;
        return static_cast<std::size_t>(h);
    }
};
PositionKey key_of(const glm::vec3& p) {
    // + 0.0f folds -0 into +0: the two compare equal, so they are the same place.
    return {{std::bit_cast<std::uint32_t>(p.x + 0.0f), std::bit_cast<std::uint32_t>(p.y + 0.0f),
             std::bit_cast<std::uint32_t>(p.z + 0.0f)}};
}

// Normals by the inverse transpose of the linear part, written with the cofactor matrix (cofactor = det * M^-T) so
// that a singular matrix still gives a direction; the sign of det keeps it pointing the same way as M^-T.
struct NormalTransform {
    glm::dmat3 cofactor;
    double sign;
    explicit NormalTransform(const glm::mat4& m) {
        const glm::dvec3 a(m[0]), b(m[1]), c(m[2]);
        cofactor = glm::dmat3(glm::cross(b, c), glm::cross(c, a), glm::cross(a, b));
        sign = glm::dot(a, glm::cross(b, c)) < 0.0 ? -1.0 : 1.0;
    }
    glm::vec3 operator()(const glm::vec3& n) const {
        const glm::dvec3 t = sign * (cofactor * glm::dvec3(n));
        const double len = glm::length(t);
        return len > 0.0 && std::isfinite(len) ? glm::vec3(t / len) : n;
    }
};

double determinant3(const glm::mat4& m) {
    const glm::dvec3 a(m[0]), b(m[1]), c(m[2]);
    return glm::dot(a, glm::cross(b, c));
}

}  // namespace

void fill_color(Mesh& mesh, const raster::Color& color) { mesh.colors.assign(mesh.positions.size(), color); }

void compute_normals(Mesh& mesh, NormalWeighting weighting, NormalSharing sharing) {
    const std::size_t n = mesh.positions.size();
    // group[i]: the slot vertex i accumulates into (itself, or the first vertex at the same position).
    std::vector<std::uint32_t> group(n);
    if (sharing == NormalSharing::ByPosition) {
        std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> first;
        first.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
            group[i] = first.try_emplace(key_of(mesh.positions[i]), static_cast<std::uint32_t>(i)).first->second;
    } else {
        for (std::size_t i = 0; i < n; ++i) group[i] = static_cast<std::uint32_t>(i);
    }
    std::vector<glm::dvec3> sum(n, glm::dvec3(0.0));
    for (const glm::uvec3& t : mesh.triangles) {
        if (t.x >= n || t.y >= n || t.z >= n) continue;
        const glm::vec3 &p0 = mesh.positions[t.x], &p1 = mesh.positions[t.y], &p2 = mesh.positions[t.z];
        if (!is_finite(p0) || !is_finite(p1) || !is_finite(p2)) continue;
        glm::dvec3 face = glm::cross(to_double(p1) - to_double(p0), to_double(p2) - to_double(p0));
        const double len = glm::length(face);
        if (!(len > 0.0) || !std::isfinite(len)) continue;
        if (weighting == NormalWeighting::UnitAverage) face /= len;
        sum[group[t.x]] += face;
        sum[group[t.y]] += face;
        sum[group[t.z]] += face;
    }
    mesh.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3& s = sum[group[i]];
        const double len = glm::length(s);
        mesh.normals[i] = len > 0.0 && std::isfinite(len) ? glm::vec3(s / len) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

void make_flat_shaded(Mesh& mesh) {
    Mesh flat;
    flat.name = mesh.name;
    flat.material = mesh.material;
    flat.world_from_model = mesh.world_from_model;
    const std::size_t n = mesh.positions.size();
    const bool has_colors = mesh.colors.size() == n, has_uvs = mesh.uvs.size() == n;
    for (const glm::uvec3& t : mesh.triangles) {
        if (t.x >= n || t.y >= n || t.z >= n) continue;
        const auto base = static_cast<std::uint32_t>(flat.positions.size());
        const glm::dvec3 p0 = to_double(mesh.positions[t.x]), p1 = to_double(mesh.positions[t.y]),
                         p2 = to_double(mesh.positions[t.z]);
        const glm::dvec3 face = glm::cross(p1 - p0, p2 - p0);
        const double len = glm::length(face);
        const glm::vec3 normal = len > 0.0 && std::isfinite(len) ? glm::vec3(face / len) : glm::vec3(0.0f, 0.0f, 1.0f);
        for (std::uint32_t corner : {t.x, t.y, t.z}) {
            flat.positions.push_back(mesh.positions[corner]);
            flat.normals.push_back(normal);
            if (has_colors) flat.colors.push_back(mesh.colors[corner]);
            if (has_uvs) flat.uvs.push_back(mesh.uvs[corner]);
        }
        flat.triangles.push_back({base, base + 1, base + 2});
    }
    // Lines and points keep their own vertices, appended after the triangles' corners.
    const auto append_vertex = [&](std::uint32_t i) {
        const auto index = static_cast<std::uint32_t>(flat.positions.size());
        flat.positions.push_back(mesh.positions[i]);
        flat.normals.push_back(mesh.normals.size() == n ? mesh.normals[i] : glm::vec3(0.0f, 0.0f, 1.0f));
        if (has_colors) flat.colors.push_back(mesh.colors[i]);
        if (has_uvs) flat.uvs.push_back(mesh.uvs[i]);
        return index;
    };
    for (const glm::uvec2& l : mesh.lines)
        if (l.x < n && l.y < n) flat.lines.push_back({append_vertex(l.x), append_vertex(l.y)});
    for (std::uint32_t p : mesh.points)
        if (p < n) flat.points.push_back(append_vertex(p));
    mesh = std::move(flat);
}

void apply_transform(Mesh& mesh, const glm::mat4& m) {
    const glm::dmat4 md(m);
    for (glm::vec3& p : mesh.positions) {
        const glm::dvec4 q = md * glm::dvec4(to_double(p), 1.0);
        p = to_float(glm::dvec3(q) / (q.w != 0.0 ? q.w : 1.0));
    }
    const NormalTransform normal_transform(m);
    for (glm::vec3& n : mesh.normals) n = normal_transform(n);
    // A mirroring transform turns counter-clockwise triangles clockwise: swap two corners so front stays front.
    if (determinant3(m) < 0.0)
        for (glm::uvec3& t : mesh.triangles) std::swap(t.y, t.z);
}

void apply_rotation(Mesh& mesh, const glm::vec3& axis, float angle_radians) {
    const float len = glm::length(axis);
    if (!(len > 0.0f)) return;
    apply_transform(mesh, glm::rotate(glm::mat4(1.0f), angle_radians, axis / len));
}

void apply_translation(Mesh& mesh, const glm::vec3& offset) {
    for (glm::vec3& p : mesh.positions) p += offset;
}

void apply_scale(Mesh& mesh, const glm::vec3& factors) { apply_transform(mesh, glm::scale(glm::mat4(1.0f), factors)); }

void apply_scale(Mesh& mesh, float factor) { apply_scale(mesh, glm::vec3(factor)); }

void Bounds::add(const glm::vec3& p) {
    if (!is_finite(p)) return;
    min = glm::min(min, p);
    max = glm::max(max, p);
}

Bounds mesh_bounds(const Mesh& mesh) {
    Bounds b;
    for (const glm::vec3& p : mesh.positions) b.add(p);
    return b;
}

Bounds model_bounds(const Model& model) {
    Bounds b;
    for (const Mesh& mesh : model.meshes) {
        const glm::dmat4 m(mesh.world_from_model);
        for (const glm::vec3& p : mesh.positions) {
            if (!is_finite(p)) continue;
            const glm::dvec4 q = m * glm::dvec4(to_double(p), 1.0);
            b.add(to_float(glm::dvec3(q) / (q.w != 0.0 ? q.w : 1.0)));
        }
    }
    return b;
}

namespace {

struct Fit {
    glm::dvec3 center{0.0};
    double scale = 1.0;
};

// Centre and scale over a set of double positions; false when none is finite.
template <class ForEach>
bool compute_fit(ForEach&& for_each_position, Fit& fit) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    bool any = false;
    for_each_position([&](const glm::dvec3& p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        any = true;
    });
    if (!any) return false;
    fit.center = 0.5 * (lo + hi);
    double farthest = 0.0;
    for_each_position([&](const glm::dvec3& p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
        farthest = std::max(farthest, glm::length(p - fit.center));
    });
    fit.scale = farthest > 0.0 && std::isfinite(farthest) ? 1.0 / farthest : 1.0;
    return true;
}

}  // namespace

bool auto_fit(Mesh& mesh) {
    Fit fit;
    const auto each = [&](auto&& f) {
        for (const glm::vec3& p : mesh.positions) f(to_double(p));
    };
    if (!compute_fit(each, fit)) return false;
    for (glm::vec3& p : mesh.positions) p = to_float((to_double(p) - fit.center) * fit.scale);
    return true;
}

bool auto_fit(Model& model) {
    // Bake node transforms in double first, so the fit sees world space exactly.
    std::vector<std::vector<glm::dvec3>> world(model.meshes.size());
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const glm::dmat4 xf(model.meshes[m].world_from_model);
        world[m].reserve(model.meshes[m].positions.size());
        for (const glm::vec3& p : model.meshes[m].positions) {
            const glm::dvec4 q = xf * glm::dvec4(to_double(p), 1.0);
            world[m].push_back(glm::dvec3(q) / (q.w != 0.0 ? q.w : 1.0));
        }
    }
    Fit fit;
    const auto each = [&](auto&& f) {
        for (const auto& positions : world)
            for (const glm::dvec3& p : positions) f(p);
    };
    if (!compute_fit(each, fit)) return false;
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        Mesh& mesh = model.meshes[m];
        for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            mesh.positions[i] = to_float((world[m][i] - fit.center) * fit.scale);
        const NormalTransform normal_transform(mesh.world_from_model);
        for (glm::vec3& n : mesh.normals) n = normal_transform(n);
        if (determinant3(mesh.world_from_model) < 0.0)
            for (glm::uvec3& t : mesh.triangles) std::swap(t.y, t.z);
        mesh.world_from_model = glm::mat4(1.0f);
    }
    // Cameras and lights keep their orientation; their positions and distances scale with the scene.
    const auto move = [&](glm::mat4& world_from_local) {
        const glm::dvec3 p(world_from_local[3]);
        world_from_local[3] = glm::vec4(to_float((p - fit.center) * fit.scale), 1.0f);
    };
    const float s = to_float(fit.scale);
    for (CameraDesc& camera : model.cameras) {
        move(camera.world_from_camera);
        camera.znear *= s;
        camera.zfar *= s;
        camera.xmag *= s;
        camera.ymag *= s;
    }
    for (LightDesc& light : model.lights) {
        move(light.world_from_light);
        light.range *= s;
    }
    return true;
}

Mesh flatten(const Model& model) {
    Mesh out;
    out.name = model.source;
    bool all_normals = !model.meshes.empty(), all_uvs = !model.meshes.empty(), any_colors = false;
    bool materials_differ = false;
    for (const Mesh& mesh : model.meshes) {
        all_normals = all_normals && mesh.normals.size() == mesh.positions.size();
        all_uvs = all_uvs && mesh.uvs.size() == mesh.positions.size();
        any_colors = any_colors || mesh.colors.size() == mesh.positions.size();
        materials_differ = materials_differ || mesh.material != model.meshes.front().material;
    }
    const auto base_color = [&](int material) {
        return material >= 0 && static_cast<std::size_t>(material) < model.materials.size()
                   ? model.materials[static_cast<std::size_t>(material)].base_color
                   : raster::Color(1.0f);
    };
    // Different materials only survive as colours; one shared material stays a material.
    const bool with_colors = any_colors || materials_differ;
    out.material = materials_differ || model.meshes.empty() ? -1 : model.meshes.front().material;
    for (const Mesh& source : model.meshes) {
        Mesh mesh = source;
        apply_transform(mesh, mesh.world_from_model);
        const auto base = static_cast<std::uint32_t>(out.positions.size());
        out.positions.insert(out.positions.end(), mesh.positions.begin(), mesh.positions.end());
        if (all_normals) out.normals.insert(out.normals.end(), mesh.normals.begin(), mesh.normals.end());
        if (all_uvs) out.uvs.insert(out.uvs.end(), mesh.uvs.begin(), mesh.uvs.end());
        if (with_colors) {
            if (mesh.colors.size() == mesh.positions.size()) {
                const raster::Color tint = materials_differ ? base_color(mesh.material) : raster::Color(1.0f);
                for (const glm::vec3& c : mesh.colors) out.colors.push_back(c * tint);
            } else {
                out.colors.insert(out.colors.end(), mesh.positions.size(), base_color(mesh.material));
            }
        }
        for (const glm::uvec3& t : mesh.triangles) out.triangles.push_back(t + base);
        for (const glm::uvec2& l : mesh.lines) out.lines.push_back(l + base);
        for (std::uint32_t p : mesh.points) out.points.push_back(p + base);
    }
    return out;
}

// [SECTION] Polygon triangulation.

namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Inclusive of the edges: a vertex lying on a candidate diagonal must block that ear.
bool in_triangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return cross2(b - a, p - a) >= 0.0 && cross2(c - b, p - b) >= 0.0 && cross2(a - c, p - c) >= 0.0;
}

}  // namespace

std::vector<glm::uvec3> triangulate_polygon(std::span<const glm::vec3> polygon) {
    const std::size_t n = polygon.size();
    std::vector<glm::uvec3> out;
    if (n < 3) return out;
    out.reserve(n - 2);
    if (n == 3) {
        out.push_back({0u, 1u, 2u});
        return out;
    }
    // Newell's normal: robust for non-planar and concave polygons, and it points along the winding.
    glm::dvec3 normal(0.0);
    const glm::dvec3 origin = to_double(polygon[0]);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 a = to_double(polygon[i]) - origin, b = to_double(polygon[(i + 1) % n]) - origin;
        normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    std::vector<std::uint32_t> remaining(n);
    for (std::size_t i = 0; i < n; ++i) remaining[i] = static_cast<std::uint32_t>(i);
    const double normal_length = glm::length(normal);
    if (normal_length > 0.0 && std::isfinite(normal_length)) {
        // A right-handed basis (u, w) of the plane with u x w = normal: the polygon is counter-clockwise in it.
        const glm::dvec3 nz = normal / normal_length;
        const glm::dvec3 helper = std::abs(nz.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        const glm::dvec3 u = glm::normalize(glm::cross(helper, nz));
        const glm::dvec3 w = glm::cross(nz, u);
        std::vector<glm::dvec2> flat(n);
        for (std::size_t i = 0; i < n; ++i) {
            const glm::dvec3 p = to_double(polygon[i]) - origin;
            flat[i] = {glm::dot(p, u), glm::dot(p, w)};
        }
        // Walk round the polygon cutting ears; a full lap without one means the rest is degenerate.
        std::size_t k = 0, misses = 0;
        while (remaining.size() > 3 && misses < remaining.size()) {
            const std::size_t m = remaining.size();
            const std::uint32_t prev = remaining[(k + m - 1) % m], cur = remaining[k % m], next = remaining[(k + 1) % m];
            const glm::dvec2 &a = flat[prev], &b = flat[cur], &c = flat[next];
            bool ear = cross2(b - a, c - b) > 0.0;
            for (std::size_t r = 0; ear && r < m; ++r) {
                const std::uint32_t q = remaining[r];
                if (q == prev || q == cur || q == next) continue;
                const glm::dvec2& p = flat[q];
                if (p == a || p == b || p == c) continue;  // a repeated corner touches the ear without crossing it
                ear = !in_triangle(p, a, b, c);
            }
            if (ear) {
                out.push_back({prev, cur, next});
                remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(k % m));
                k = k % m == 0 ? 0 : (k % m) - 1;  // re-examine the previous corner, which just changed
                misses = 0;
            } else {
                k = (k + 1) % m;
                ++misses;
            }
        }
    }
    for (std::size_t i = 1; i + 1 < remaining.size(); ++i) out.push_back({remaining[0], remaining[i], remaining[i + 1]});
    return out;
}

// [SECTION] Procedural meshes. Grid vertex (i, j) has its own index; the last row and column repeat the first
// with bit-identical positions (same trig inputs), so the seams close.

namespace {

constexpr double kPi = std::numbers::pi;

// Two CCW triangles over the grid quad whose corners, seen from outside, are a (bottom left), b (bottom right),
// c (top right), d (top left).
void add_quad(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    mesh.triangles.push_back({a, b, c});
    mesh.triangles.push_back({a, c, d});
}

}  // namespace

Mesh make_uv_sphere(int stacks, int slices, float radius) {
    stacks = std::max(stacks, 2);
    slices = std::max(slices, 3);
    Mesh mesh;
    mesh.name = "sphere";
    const int columns = slices + 1;
    // Ring i = 0 is the south pole, i = stacks the north pole; at the poles each column has its own vertex (for its
    // u) at exactly (0, -+r, 0).
    for (int i = 0; i <= stacks; ++i) {
        const double polar = kPi * i / stacks;
        const double ring = (i == 0 || i == stacks) ? 0.0 : std::sin(polar);
        const double y = i == 0 ? -1.0 : i == stacks ? 1.0 : -std::cos(polar);
        for (int j = 0; j <= slices; ++j) {
            const double longitude = 2.0 * kPi * (j % slices) / slices;
            const glm::dvec3 n(ring * std::sin(longitude), y, ring * std::cos(longitude));
            const glm::vec3 normal = glm::vec3(n);
            mesh.normals.push_back(i == 0 || i == stacks ? glm::vec3(0.0f, static_cast<float>(y), 0.0f) : glm::normalize(normal));
            mesh.positions.push_back(radius * glm::vec3(n));
            // A pole vertex sits mid-way along its triangle's edge in u; the spare last column stays at u = 1.
            const double u = (i == 0 || i == stacks) ? std::min(1.0, (j + 0.5) / slices) : static_cast<double>(j) / slices;
            mesh.uvs.push_back({static_cast<float>(u), static_cast<float>(static_cast<double>(i) / stacks)});
        }
    }
    const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * columns + j); };
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            if (i == 0) mesh.triangles.push_back({at(0, j), at(1, j + 1), at(1, j)});
            else if (i == stacks - 1) mesh.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j)});
            else add_quad(mesh, at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
        }
    return mesh;
}

Mesh make_cube(float size) {
    const float h = 0.5f * size;
    Mesh mesh;
    mesh.name = "cube";
    // Each face: outward normal n and in-face axes s (right), t (up) with s x t = n, so bl, br, tr, tl is CCW.
    struct Face {
        glm::vec3 n, s, t;
    };
    const Face faces[] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},  {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},  {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    const glm::vec2 corners[] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const Face& f : faces) {
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        for (const glm::vec2& c : corners) {
            // Every coordinate is exactly -h or +h, so corners shared by three faces are bit-identical.
            mesh.positions.push_back(h * (f.n + c.x * f.s + c.y * f.t));
            mesh.normals.push_back(f.n);
            mesh.uvs.push_back(0.5f * (c + 1.0f));
        }
        add_quad(mesh, base, base + 1, base + 2, base + 3);
    }
    return mesh;
}

Mesh make_plane(float size, int divisions) {
    divisions = std::max(divisions, 1);
    const float h = 0.5f * size;
    Mesh mesh;
    mesh.name = "plane";
    for (int k = 0; k <= divisions; ++k)
        for (int i = 0; i <= divisions; ++i) {
            const float s = static_cast<float>(i) / static_cast<float>(divisions);
            const float t = static_cast<float>(k) / static_cast<float>(divisions);
            // Seen from +Y with -Z up the screen: x grows to the right, -z upwards.
            mesh.positions.push_back({-h + size * s, 0.0f, h - size * t});
            mesh.normals.push_back({0.0f, 1.0f, 0.0f});
            mesh.uvs.push_back({s, t});
        }
    const auto at = [&](int i, int k) { return static_cast<std::uint32_t>(k * (divisions + 1) + i); };
    for (int k = 0; k < divisions; ++k)
        for (int i = 0; i < divisions; ++i) add_quad(mesh, at(i, k), at(i + 1, k), at(i + 1, k + 1), at(i, k + 1));
    return mesh;
}

Mesh make_torus(float major_radius, float minor_radius, int rings, int sides) {
    rings = std::max(rings, 3);
    sides = std::max(sides, 3);
    Mesh mesh;
    mesh.name = "torus";
    for (int i = 0; i <= rings; ++i) {
        const double around = 2.0 * kPi * (i % rings) / rings;
        const glm::dvec3 radial(std::sin(around), 0.0, std::cos(around));
        for (int j = 0; j <= sides; ++j) {
            const double tube = 2.0 * kPi * (j % sides) / sides;
            const glm::dvec3 n = std::cos(tube) * radial + glm::dvec3(0.0, std::sin(tube), 0.0);
            mesh.positions.push_back(glm::vec3(static_cast<double>(major_radius) * radial + static_cast<double>(minor_radius) * n));
            mesh.normals.push_back(glm::vec3(glm::normalize(n)));
            mesh.uvs.push_back({static_cast<float>(static_cast<double>(i) / rings), static_cast<float>(static_cast<double>(j) / sides)});
        }
    }
    const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (sides + 1) + j); };
    // Seen from outside at (0, 0, R + r): i grows towards +X (right), j towards +Y (up).
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < sides; ++j) add_quad(mesh, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    return mesh;
}

}  // namespace app
