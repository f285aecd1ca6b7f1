// The contract between the pipeline and a shader (shaders_cpu/). A shader is a plain type:
//   using Varyings = ...;                        interpolated per fragment (kFloatCount<Varyings> floats)
//   using Face = ...;                            optional: computed once per triangle (flat shading), never interpolated,
//   Face face(uint32_t i0, uint32_t i1, uint32_t i2[, uint32_t triangle]) const;  from its corners [and its index in
//                                                  the draw's triangle list, for ids]
//   VertexOut<Varyings> vertex(uint32_t i) const;  clip-space position + varyings of vertex i; a pure function of i,
//                                                  called again for the corners of a triangle that is clipped
//   glm::vec3 fragment(const Varyings&, const FragmentInput&[, const Face&][, const Derivatives<Varyings>&]) const;
// The pipeline is a template over the shader: no virtual call and no mode switch per pixel.
#pragma once

#include "raster/lanes.h"
#include "raster/varyings.h"
#include "raster/vec3.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <concepts>
#include <cstdint>

namespace raster {

template <class V>
struct VertexOut {
    glm::vec4 pos_clip;
    V varyings;
};

struct FragmentInput {
    int x, y;
    float depth;  // window depth in [0, 1]
    bool front_facing;
};

struct NoFace {};

// How a fragment reaches the colour buffer. Overdraw counts fragments in the red channel.
enum class ColorWrite { Replace, CountInRed };

template <class S>
concept ShaderProgram = VaryingBlock<typename S::Varyings> &&
    requires(const S& s, std::uint32_t i) {
        { s.vertex(i) } -> std::same_as<VertexOut<typename S::Varyings>>;
    };

template <class S>
concept HasFace = requires { typename S::Face; };

template <class S>
struct FaceOf { using type = NoFace; };
template <HasFace S>
struct FaceOf<S> { using type = typename S::Face; };

// The per-triangle Face of a shader that has one, from the corners, or from the corners and the triangle's index.
template <HasFace S>
typename S::Face face_of(const S& s, const glm::uvec3& t, std::uint32_t triangle) {
    if constexpr (requires { s.face(t.x, t.y, t.z, triangle); }) return s.face(t.x, t.y, t.z, triangle);
    else return s.face(t.x, t.y, t.z);
}

template <class S>
constexpr ColorWrite color_write_of() {
    if constexpr (requires { S::kColorWrite; }) return S::kColorWrite;
    else return ColorWrite::Replace;
}

// Screen-space derivatives of the varyings at a fragment (per pixel step in x and y), for texture level of detail.
template <class V>
struct Derivatives {
    V ddx, ddy;
};

// A shader that declares `static constexpr bool kNeedsDerivatives = true` gets them as a third fragment argument;
// the others pay nothing for them.
template <class S>
concept WantsDerivatives = requires { requires S::kNeedsDerivatives; };

// The fragment stage over lanes: a shader that declares its varyings over a lane type F,
//   template <class F> using VaryingsOf = ...;    VaryingsOf<float> is Varyings; VaryingsOf<Float8> the same fields in
//                                                  lanes, so its floats are Varyings' floats, 8 at a time
//   template <class F> Vec3<F> shade(const VaryingsOf<F>&, const FragmentOf<F>&[, const Face&][, const Derivatives&]) const;
// is run on 8 fragments at once by the pipeline, from the very source its scalar fragment() runs.
template <class F>
struct FragmentOf {
    F depth;  // window depth in [0, 1]
    bool front_facing;
};

template <class S>
concept LaneShader = requires { typename S::template VaryingsOf<Float8>; } && (color_write_of<S>() == ColorWrite::Replace) &&
                     (kFloatCount<typename S::Varyings> == 0 ? std::is_empty_v<typename S::template VaryingsOf<Float8>>
                                                             : sizeof(typename S::template VaryingsOf<Float8>) ==
                                                                   kFloatCount<typename S::Varyings> * sizeof(Float8));

template <LaneShader S>
using LaneVaryings = typename S::template VaryingsOf<Float8>;

// The vertex stage on 8 vertices at once (first .. first + 7), each lane the bits of vertex() on its vertex: a
// shader that has it runs its vertex stage in lanes (DrawJob::vertex_task_here).
template <class V>
struct LaneVertexOut {
    WideVec4<Float8> pos_clip;
    V varyings;
};
template <class S>
concept LaneVertexShader = LaneShader<S> && requires(const S& s, std::uint32_t first) {
    { s.vertex_lanes(first) } -> std::same_as<LaneVertexOut<LaneVaryings<S>>>;
};

template <LaneShader S>
WideVec3<Float8> shade_lanes(const S& s, const LaneVaryings<S>& v, const FragmentOf<Float8>& f, const typename FaceOf<S>::type& face,
                             const Derivatives<LaneVaryings<S>>* derivatives = nullptr) {
    if constexpr (HasFace<S> && WantsDerivatives<S>) return s.template shade<Float8>(v, f, face, *derivatives);
    else if constexpr (HasFace<S>) return s.template shade<Float8>(v, f, face);
    else if constexpr (WantsDerivatives<S>) return s.template shade<Float8>(v, f, *derivatives);
    else return s.template shade<Float8>(v, f);
}

// Calls the fragment stage with what the shader declares: the per-triangle Face, or the derivatives, or neither.
template <class S>
glm::vec3 shade_fragment(const S& s, const typename S::Varyings& v, const FragmentInput& f, const typename FaceOf<S>::type& face,
                         const Derivatives<typename S::Varyings>* derivatives = nullptr) {
    if constexpr (HasFace<S> && WantsDerivatives<S>) return s.fragment(v, f, face, *derivatives);  // flat + texture
    else if constexpr (HasFace<S>) return s.fragment(v, f, face);
    else if constexpr (WantsDerivatives<S>) return s.fragment(v, f, *derivatives);
    else return s.fragment(v, f);
}

}  // namespace raster
