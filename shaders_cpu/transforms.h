// What every 3D shader needs to place a vertex: the mesh's streams and the matrices, named dst_from_src.
#pragma once

#include "raster/mesh_view.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace shaders {

struct Transforms {
    glm::mat4 view_from_model{1.0f};
    glm::mat4 clip_from_view{1.0f};
    glm::mat3 normal_view_from_model{1.0f};  // inverse transpose of modelview (normals are w = 0 vectors)

    static Transforms make(const glm::mat4& view_from_model, const glm::mat4& clip_from_view) {
        return {view_from_model, clip_from_view, glm::mat3(glm::transpose(glm::inverse(view_from_model)))};
    }
};

// Where a vertex's albedo comes from. Each choice is a separate shader type, so a scene without vertex colours or
// textures interpolates neither. The texture kinds (shaders_cpu/textured.h) multiply the texel by the material colour
// and, with TextureVertexColor, by the vertex colour too (glTF's rule for COLOR_0).
enum class Albedo { Uniform, VertexColor, Texture, TextureVertexColor };

}  // namespace shaders
