// What every 3D shader needs to place a vertex: the mesh's streams and the matrices, named dst_from_src.
#pragma once

#include "raster/lanes.h"
#include "raster/mesh_view.h"
#include "raster/vec3.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <array>

namespace shaders {

struct Transforms {
    glm::mat4 view_from_model{1.0f};
    glm::mat4 clip_from_view{1.0f};
    glm::mat3 normal_view_from_model{1.0f};  // inverse transpose of modelview (normals are w = 0 vectors)

    static Transforms make(const glm::mat4& view_from_model, const glm::mat4& clip_from_view) {
        return {view_from_model, clip_from_view, glm::mat3(glm::transpose(glm::inverse(view_from_model)))};
    }
};

// glm's matrix products over the lanes of 8 vertices, in glm's order of operations, so that each lane has the bits of
// the product on its one vertex (the build turns off FMA contraction): mat4 * vec4 is (m0 x + m1 y) + (m2 z + m3 w)
// column by column, mat3 * vec3 is (m0 x + m1 y) + m2 z.
inline raster::WideVec4<raster::Float8> transform_point(const glm::mat4& m, const raster::WideVec3<raster::Float8>& p) {
    std::array<raster::Float8, 4> r;
    for (int i = 0; i < 4; ++i) r[i] = (m[0][i] * p.x + m[1][i] * p.y) + (m[2][i] * p.z + m[3][i] * 1.0f);
    return {r[0], r[1], r[2], r[3]};
}
inline raster::WideVec3<raster::Float8> transform_vector(const glm::mat3& m, const raster::WideVec3<raster::Float8>& v) {
    std::array<raster::Float8, 3> r;
    for (int i = 0; i < 3; ++i) r[i] = m[0][i] * v.x + m[1][i] * v.y + m[2][i] * v.z;
    return {r[0], r[1], r[2]};
}

// Where a vertex's albedo comes from. Each choice is a separate shader type, so a scene without vertex colours or
// textures interpolates neither. The texture kinds (shaders_cpu/textured.h) multiply the texel by the material colour
// and, with TextureVertexColor, by the vertex colour too (glTF's rule for COLOR_0).
enum class Albedo { Uniform, VertexColor, Texture, TextureVertexColor };

}  // namespace shaders
