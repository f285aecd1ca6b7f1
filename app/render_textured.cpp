#include "app/render_textured.h"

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
raster::DrawStats draw(const S& shader, const TexturedDraw& d, const raster::DrawState& state, raster::Framebuffer& frame) {
    return raster::draw(shader, static_cast<std::uint32_t>(d.mesh.positions.size()), d.mesh.triangles, state, frame);
}

template <shaders::Albedo A, raster::TextureFilter F>
raster::DrawStats draw_with(const TexturedDraw& d, Shading shading, const raster::DrawState& state, raster::Framebuffer& frame) {
    using namespace shaders;
    switch (shading) {
        case Shading::Unlit: return draw(make_textured<TexturedUnlitShader<A, F>>(d), d, state, frame);
        case Shading::Blinn: return draw(make_textured<TexturedPhongShader<A, Specular::Blinn, F>>(d), d, state, frame);
        case Shading::Phong: return draw(make_textured<TexturedPhongShader<A, Specular::Phong, F>>(d), d, state, frame);
        // Gouraud and flat fold vertex colours into their per-vertex or per-face lighting: one type serves both.
        case Shading::Gouraud: return draw(make_textured<TexturedGouraudShader<F>>(d), d, state, frame);
        case Shading::Flat: return draw(make_textured<TexturedFlatShader<F>>(d), d, state, frame);
    }
    return {};
}

template <raster::TextureFilter F>
raster::DrawStats draw_filtered(const TexturedDraw& d, Shading shading, const raster::DrawState& state, raster::Framebuffer& frame) {
    const bool colored = d.mesh.colors.size() == d.mesh.positions.size();
    if (colored && shading != Shading::Gouraud && shading != Shading::Flat)
        return draw_with<shaders::Albedo::TextureVertexColor, F>(d, shading, state, frame);
    return draw_with<shaders::Albedo::Texture, F>(d, shading, state, frame);
}

}  // namespace

// The sampler's filter becomes a type here, once per draw.
raster::DrawStats draw_textured(const TexturedDraw& d, Shading shading, const raster::DrawState& state, raster::Framebuffer& frame) {
    switch (d.binding.sampler.filter) {
        case raster::TextureFilter::Nearest: return draw_filtered<raster::TextureFilter::Nearest>(d, shading, state, frame);
        case raster::TextureFilter::Bilinear: return draw_filtered<raster::TextureFilter::Bilinear>(d, shading, state, frame);
        case raster::TextureFilter::Trilinear: break;
    }
    return draw_filtered<raster::TextureFilter::Trilinear>(d, shading, state, frame);
}

}  // namespace app
