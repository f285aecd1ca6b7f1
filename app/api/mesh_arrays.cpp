#include "app/api/mesh_arrays.h"

#include "app/scene/mesh_transform.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace app {
namespace {

using rendu::Error;

std::vector<glm::vec3> vec3s(const std::vector<float>& v) {
    std::vector<glm::vec3> out(v.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    return out;
}

}  // namespace

Mesh mesh_from_arrays(const rendu::Mesh& m, std::size_t index) {
    const std::string name = "mesh " + std::to_string(index);
    if (m.positions.size() % 3 != 0)
        throw Error(name + ": positions hold " + std::to_string(m.positions.size()) + " floats, not 3 a vertex");
    if (m.triangles.size() % 3 != 0)
        throw Error(name + ": triangles hold " + std::to_string(m.triangles.size()) + " indices, not 3 a triangle");
    const std::size_t vertices = m.positions.size() / 3;
    const auto per_vertex = [&](const std::vector<float>& v, std::size_t width, const char* what) {
        if (!v.empty() && v.size() != width * vertices)
            throw Error(name + ": " + what + " hold " + std::to_string(v.size()) + " floats, not " + std::to_string(width) + " for each of the " +
                        std::to_string(vertices) + " vertices");
    };
    per_vertex(m.normals, 3, "normals");
    per_vertex(m.uvs, 2, "uvs");
    per_vertex(m.colors, 3, "colors");
    for (const std::vector<float>* v : {&m.positions, &m.normals, &m.uvs, &m.colors})
        for (std::size_t i = 0; i < v->size(); ++i)
            if (!std::isfinite((*v)[i])) throw Error(name + ": value " + std::to_string(i) + " is not a finite number");
    Mesh mesh;
    mesh.name = name;
    mesh.positions = vec3s(m.positions);
    mesh.triangles.reserve(m.triangles.size() / 3);
    for (std::size_t t = 0; t < m.triangles.size(); t += 3) {
        const glm::uvec3 tri(m.triangles[t], m.triangles[t + 1], m.triangles[t + 2]);
        if (const std::uint32_t top = std::max({tri.x, tri.y, tri.z}); top >= vertices)
            throw Error(name + ": triangle " + std::to_string(t / 3) + " has index " + std::to_string(top) + ", past the last of " +
                        std::to_string(vertices) + " vertices");
        mesh.triangles.push_back(tri);
    }
    mesh.colors = vec3s(m.colors);
    for (std::size_t i = 0; i + 1 < m.uvs.size(); i += 2) mesh.uvs.emplace_back(m.uvs[i], m.uvs[i + 1]);
    if (m.normals.empty()) compute_normals(mesh);
    else mesh.normals = vec3s(m.normals);
    return mesh;
}

}  // namespace app
