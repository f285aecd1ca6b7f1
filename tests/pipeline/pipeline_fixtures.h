// Small meshes and shaders for the pipeline tests, built here so that the tests depend on raster/ alone.
#pragma once

#include "raster/draw.h"
#include "tests/pipeline/probe_shaders.h"
#include "shaders_cpu/debug_views.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <vector>

namespace fixtures {

struct TestMesh {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::uvec3> triangles;
    raster::MeshView view() const { return {positions, normals, {}, {}, triangles}; }
};

// A closed UV sphere: poles and the seam share vertices, counter-clockwise seen from outside.
inline TestMesh uv_sphere(int stacks, int slices) {
    TestMesh m;
    m.positions.push_back({0, 1, 0});
    for (int i = 1; i < stacks; ++i) {
        const float phi = glm::pi<float>() * i / stacks;
        for (int j = 0; j < slices; ++j) {
            const float theta = 2.0f * glm::pi<float>() * j / slices;
            m.positions.push_back({std::sin(phi) * std::sin(theta), std::cos(phi), std::sin(phi) * std::cos(theta)});
        }
    }
    m.positions.push_back({0, -1, 0});
    const auto ring = [&](int i, int j) { return static_cast<unsigned>(1 + (i - 1) * slices + (j % slices)); };
    const unsigned bottom = static_cast<unsigned>(m.positions.size() - 1);
    for (int j = 0; j < slices; ++j) {
        m.triangles.push_back({0u, ring(1, j), ring(1, j + 1)});
        for (int i = 1; i + 1 < stacks; ++i) {
            m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
            m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
        }
        m.triangles.push_back({ring(stacks - 1, j), bottom, ring(stacks - 1, j + 1)});
    }
    m.normals = m.positions;
    return m;
}

using probes::ClipSpaceShader;

// Clip-space positions from window pixel coordinates (y down) for a W x H target, at w = 1.
inline glm::vec4 clip_from_window(float x, float y, float width, float height, float z = 0.0f) {
    return {2.0f * x / width - 1.0f, 1.0f - 2.0f * y / height, z, 1.0f};
}

inline raster::DrawState overdraw_state() {
    raster::DrawState s;
    s.cull = raster::Cull::None;
    s.depth_test = false;
    return s;
}

// Red channel = fragments per pixel.
inline std::vector<int> counts(const raster::Framebuffer& fb) {
    std::vector<int> c(fb.color.size());
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = fb.color.data()[i].r;
    return c;
}

}  // namespace fixtures
