#include "app/render/render_textured.h"

namespace app {
namespace {

template <class S>
S make_textured(const TexturedDraw& d) {
    S s;
    s.mesh = {d.mesh.positions, d.mesh.normals, d.mesh.colors, d.mesh.uvs, d.mesh.triangles};
    s.transforms = d.transforms;
    s.base_color = d.base_color;
    s.binding = d.binding;
    s.two_sided = d.two_sided;
    if constexpr (requires { s.lighting; }) s.lighting = d.lighting;
    if constexpr (requires { s.vertex_colors; }) s.vertex_colors = d.mesh.colors.size() == d.mesh.positions.size();
    return s;
}

template <class S>
void add(const S& shader, const TexturedDraw& d, const raster::DrawState& state, raster::DrawBatch& batch) {
    batch.add(shader, static_cast<std::uint32_t>(d.mesh.positions.size()), d.mesh.triangles, state);
}

template <shaders::Albedo A, shaders::Sampling P>
void add_with(const TexturedDraw& d, Shading shading, const raster::DrawState& state, raster::DrawBatch& batch) {
    using namespace shaders;
    switch (shading) {
        case Shading::Unlit: return add(make_textured<TexturedUnlitShader<A, P>>(d), d, state, batch);
        case Shading::Blinn: {
            auto blinn = make_textured<TexturedPhongShader<A, P>>(d);
            blinn.specular = Specular::Blinn;
            return add(blinn, d, state, batch);
        }
        case Shading::Phong: return add(make_textured<TexturedPhongShader<A, P>>(d), d, state, batch);
        // Gouraud and flat fold vertex colours into their per-vertex or per-face lighting: one type serves both.
        case Shading::Gouraud: return add(make_textured<TexturedGouraudShader<P>>(d), d, state, batch);
        case Shading::Flat: return add(make_textured<TexturedFlatShader<P>>(d), d, state, batch);
    }
}

template <shaders::Sampling P>
void add_sampled(const TexturedDraw& d, Shading shading, const raster::DrawState& state, raster::DrawBatch& batch) {
    const bool colored = d.mesh.colors.size() == d.mesh.positions.size();
    if (colored && shading != Shading::Gouraud && shading != Shading::Flat)
        return add_with<shaders::Albedo::TextureVertexColor, P>(d, shading, state, batch);
    return add_with<shaders::Albedo::Texture, P>(d, shading, state, batch);
}

}  // namespace

// Trilinear filtering, which needs the uv derivatives, becomes a type here, once per draw; the shader reads nearest or
// bilinear from the sampler.
void add_textured(const TexturedDraw& d, Shading shading, const raster::DrawState& state, raster::DrawBatch& batch) {
    if (d.binding.sampler.filter == raster::TextureFilter::Trilinear) return add_sampled<shaders::Sampling::Mipmapped>(d, shading, state, batch);
    return add_sampled<shaders::Sampling::Level0>(d, shading, state, batch);
}

}  // namespace app
