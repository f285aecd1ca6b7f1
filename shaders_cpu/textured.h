// Textured shaders (the handout's §7.1): the mesh's uv, with the material's texture transform applied in the vertex
// stage, is a 2-float varying; the fragment samples the texture with the material's sampler, its level of detail from
// the uv derivatives the pipeline hands over. albedo = texel * base colour [* vertex colour]; texel alpha is ignored.
#pragma once

#include "shaders_cpu/shader_base.h"
#include "raster/texture.h"

#include <glm/geometric.hpp>
#include <glm/mat2x2.hpp>
#include <glm/vec2.hpp>

#include <type_traits>

namespace shaders {

using raster::Vec2;

template <Albedo A>
inline constexpr bool kVertexColored = A == Albedo::VertexColor || A == Albedo::TextureVertexColor;

// What a textured shader's type fixes of its sampler. Nearest and bilinear read level 0 at the uv alone: one shader
// serves both and takes the filter from the sampler, a branch once per 8 fragments, taken the same way all draw long
// (it measured as fast as a type per filter: docs/build.md). Trilinear picks levels from the uv derivatives, which
// the pipeline computes only for a shader that asks for them: a type of its own.
enum class Sampling { Level0, Mipmapped };

// A texture bound to a draw. The uv transform is affine, so applying it per vertex commutes with interpolation and
// with the derivatives. A null texture samples as white.
struct TextureBinding {
    const raster::Texture2D* texture = nullptr;
    raster::Sampler sampler;  // its filter picks the shader's Sampling (app/render/render_textured.cpp)
    glm::mat2 uv_matrix{1.0f};
    glm::vec2 uv_offset{0.0f};

    glm::vec2 transform(glm::vec2 uv) const { return uv_offset + uv_matrix * uv; }
    // One fragment (L = float) or 8 (L = Float8), the same bits per lane. Level0 samples bilinear unless the sampler
    // says nearest.
    template <Sampling P, class L>
    Vec3<L> sample(const Vec2<L>& uv, const Vec2<L>& duv_dx, const Vec2<L>& duv_dy) const {
        if (texture == nullptr) return Vec3<L>(1.0f);
        if constexpr (P == Sampling::Mipmapped) return with_filter<raster::TextureFilter::Trilinear, L>(uv, duv_dx, duv_dy);
        else if (sampler.filter == raster::TextureFilter::Nearest) return with_filter<raster::TextureFilter::Nearest, L>(uv, duv_dx, duv_dy);
        else return with_filter<raster::TextureFilter::Bilinear, L>(uv, duv_dx, duv_dy);
    }

private:
    template <raster::TextureFilter F, class L>
    Vec3<L> with_filter(const Vec2<L>& uv, const Vec2<L>& duv_dx, const Vec2<L>& duv_dy) const {
        if constexpr (std::is_same_v<L, float>) return glm::vec3(texture->sample_as<F>(uv, duv_dx, duv_dy, sampler));
        else return texture->sample_as<F>(uv, duv_dx, duv_dy, sampler);
    }
};

struct TexturedShaderBase : MeshShaderBase {
    TextureBinding binding;

    glm::vec2 uv(std::uint32_t i) const { return binding.transform(mesh.uvs[i]); }
};

// Each textured shader takes its Sampling P as a type parameter: only a mipmapped one asks the pipeline for
// derivatives (a shader that samples nearest or bilinear pays for none). Without derivatives the pipeline calls
// shade() without its last argument: the shaders below default it to zero. Each is written once over a lane type L,
// as the untextured shaders are; the texture is sampled 8 lanes at a time too.
template <Sampling P>
inline constexpr bool kNeedsDerivativesFor = P == Sampling::Mipmapped;

// Unlit: texel * albedo. 2 floats per pixel, 5 with vertex colours.
template <Albedo A, Sampling P>
struct TexturedUnlitShader : TexturedShaderBase {
    static constexpr bool kNeedsDerivatives = kNeedsDerivativesFor<P>;
    template <class L> struct Plain { Vec2<L> uv; };
    template <class L> struct Colored { Vec2<L> uv; Vec3<L> color; };
    template <class L> using VaryingsOf = std::conditional_t<kVertexColored<A>, Colored<L>, Plain<L>>;
    using Varyings = VaryingsOf<float>;

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const {
        if constexpr (kVertexColored<A>) return {pos_clip(pos_view(i)), {uv(i), albedo<A>(i)}};
        else return {pos_clip(pos_view(i)), {uv(i)}};
    }
    template <class L>
    Vec3<L> shade(const VaryingsOf<L>& in, const raster::FragmentOf<L>&, const raster::Derivatives<VaryingsOf<L>>& d = {}) const {
        const Vec3<L> t = binding.sample<P, L>(in.uv, d.ddx.uv, d.ddy.uv);
        if constexpr (kVertexColored<A>) return t * in.color;
        else return t * Vec3<L>(base_color);
    }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f, const raster::Derivatives<Varyings>& d = {}) const {
        return shade<float>(in, {f.depth, f.front_facing}, d);
    }
};

// Gouraud as the handout writes it, c = (Ka + Kd <n, uL>) texel + Ks <s, t>^es white: the lighting is evaluated per
// vertex and carried as two colours, the factor of the albedo (vertex albedo folded in) and the specular, plus the uv:
// 8 floats per pixel. Vertex colours cost nothing more here, so one type serves both (vertex_colors picks).
template <Sampling P>
struct TexturedGouraudShader : TexturedShaderBase {
    static constexpr bool kNeedsDerivatives = kNeedsDerivativesFor<P>;
    template <class L> struct VaryingsOf { Vec3<L> albedo_scale, specular; Vec2<L> uv; };
    using Varyings = VaryingsOf<float>;
    LightingUniforms lighting;
    bool vertex_colors = false;

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const {
        const glm::vec3 p = pos_view(i);
        const SplitLighting l = phong_split(towards_eye(normal_view(i), p), p, lighting);
        const glm::vec3 a = vertex_colors ? albedo<Albedo::VertexColor>(i) : base_color;
        return {pos_clip(p), {l.albedo_scale * a, l.specular, uv(i)}};
    }
    template <class L>
    Vec3<L> shade(const VaryingsOf<L>& in, const raster::FragmentOf<L>&, const raster::Derivatives<VaryingsOf<L>>& d = {}) const {
        return in.albedo_scale * binding.sample<P, L>(in.uv, d.ddx.uv, d.ddy.uv) + in.specular;
    }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f, const raster::Derivatives<Varyings>& d = {}) const {
        return shade<float>(in, {f.depth, f.front_facing}, d);
    }
};

// Flat: the face's lighting (face normal at the centroid, as FlatShader) times the texel at each fragment.
template <Sampling P>
struct TexturedFlatShader : TexturedShaderBase {
    static constexpr bool kNeedsDerivatives = kNeedsDerivativesFor<P>;
    template <class L> struct VaryingsOf { Vec2<L> uv; };
    using Varyings = VaryingsOf<float>;
    struct Face { glm::vec3 albedo_scale, specular; };
    LightingUniforms lighting;
    bool vertex_colors = false;

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const { return {pos_clip(pos_view(i)), {uv(i)}}; }
    Face face(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2) const {
        const glm::vec3 p0 = pos_view(i0), p1 = pos_view(i1), p2 = pos_view(i2);
        const glm::vec3 n = towards_eye(safe_normalize(glm::cross(p1 - p0, p2 - p0)), (p0 + p1 + p2) / 3.0f);
        const glm::vec3 albedo_mean = vertex_colors ? (albedo<Albedo::VertexColor>(i0) + albedo<Albedo::VertexColor>(i1) +
                                                       albedo<Albedo::VertexColor>(i2)) / 3.0f
                                                    : base_color;
        const SplitLighting l = phong_split(n, (p0 + p1 + p2) / 3.0f, lighting);
        return {l.albedo_scale * albedo_mean, l.specular};
    }
    template <class L>
    Vec3<L> shade(const VaryingsOf<L>& in, const raster::FragmentOf<L>&, const Face& face,
                  const raster::Derivatives<VaryingsOf<L>>& d = {}) const {
        return Vec3<L>(face.albedo_scale) * binding.sample<P, L>(in.uv, d.ddx.uv, d.ddy.uv) + Vec3<L>(face.specular);
    }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f, const Face& face, const raster::Derivatives<Varyings>& d = {}) const {
        return shade<float>(in, {f.depth, f.front_facing}, face, d);
    }
};

// Phong / Blinn-Phong (as `specular` says) per fragment with the texel as albedo: 8 floats per pixel, 11 with vertex colours.
template <Albedo A, Sampling P>
struct TexturedPhongShader : TexturedShaderBase {
    static constexpr bool kNeedsDerivatives = kNeedsDerivativesFor<P>;
    template <class L> struct Plain { Vec3<L> normal_view, pos_view; Vec2<L> uv; };
    template <class L> struct Colored { Vec3<L> normal_view, pos_view; Vec2<L> uv; Vec3<L> color; };
    template <class L> using VaryingsOf = std::conditional_t<kVertexColored<A>, Colored<L>, Plain<L>>;
    using Varyings = VaryingsOf<float>;
    LightingUniforms lighting;
    Specular specular = Specular::Phong;

    raster::VertexOut<Varyings> vertex(std::uint32_t i) const {
        const glm::vec3 p = pos_view(i);
        if constexpr (kVertexColored<A>) return {pos_clip(p), {normal_view(i), p, uv(i), albedo<A>(i)}};
        else return {pos_clip(p), {normal_view(i), p, uv(i)}};
    }
    template <class L>
    Vec3<L> shade(const VaryingsOf<L>& in, const raster::FragmentOf<L>& f, const raster::Derivatives<VaryingsOf<L>>& d = {}) const {
        const Vec3<L> n = facing(safe_normalize(in.normal_view), f.front_facing);
        Vec3<L> color = binding.sample<P, L>(in.uv, d.ddx.uv, d.ddy.uv);
        if constexpr (kVertexColored<A>) color = color * in.color;
        else color = color * Vec3<L>(base_color);
        return lit<L>(n, in.pos_view, color, lighting, specular);
    }
    glm::vec3 fragment(const Varyings& in, const raster::FragmentInput& f, const raster::Derivatives<Varyings>& d = {}) const {
        return shade<float>(in, {f.depth, f.front_facing}, d);
    }
};

}  // namespace shaders
