// The textured draws of render_3d, in their own translation unit: the texture shaders' pipeline instantiations
// compile beside the untextured ones instead of after them.
#pragma once

#include "app/scene/model.h"
#include "app/scene/render_settings.h"
#include "raster/draw_batch.h"
#include "shaders_cpu/textured.h"

namespace app {

struct TexturedDraw {
    const Mesh& mesh;
    shaders::Transforms transforms;
    glm::vec3 base_color;
    shaders::LightingUniforms lighting;
    shaders::TextureBinding binding;
    bool two_sided = false;  // a double-sided material: each side lit with the normal facing it
};

// Queues the draw into batch. The mesh must have one uv per position. Vertex colours, when the mesh has them, multiply
// the texel. The mesh and the binding's texture must outlive the batch's submit().
void add_textured(const TexturedDraw& d, Shading shading, const raster::DrawState& state, raster::DrawBatch& batch);

}  // namespace app
