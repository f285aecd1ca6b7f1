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

template <shaders::Albedo A>
raster::DrawStats draw_with(const TexturedDraw& d, Shading shading, const raster::DrawState& state, raster::Framebuffer& frame) {
    using namespace shaders;
    switch (shading) {
        case Shading::Unlit: return draw(make_textured<TexturedUnlitShader<A>>(d), d, state, frame);
        case Shading::Blinn: return draw(make_textured<TexturedPhongShader<A, Specular::Blinn>>(d), d, state, frame);
        case Shading::Phong: return draw(make_textured<TexturedPhongShader<A, Specular::Phong>>(d), d, state, frame);
        default: break;
    }
    return {};
}

}  // namespace

raster::DrawStats draw_textured(const TexturedDraw& d, Shading shading, const raster::DrawState& state, raster::Framebuffer& frame) {
    // Gouraud and flat fold vertex colours into their per-vertex or per-face lighting: one type serves both.
    if (shading == Shading::Gouraud) return draw(make_textured<shaders::TexturedGouraudShader>(d), d, state, frame);
    if (shading == Shading::Flat) return draw(make_textured<shaders::TexturedFlatShader>(d), d, state, frame);
    const bool colored = d.mesh.colors.size() == d.mesh.positions.size();
    return colored ? draw_with<shaders::Albedo::TextureVertexColor>(d, shading, state, frame)
                   : draw_with<shaders::Albedo::Texture>(d, shading, state, frame);
}

}  // namespace app
