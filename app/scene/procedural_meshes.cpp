#include "app/scene/procedural_meshes.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace app {

// Grid vertex (i, j) has its own index; the last row and column repeat the first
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
