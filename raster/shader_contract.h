// The contract between the pipeline and a shader (shaders_cpu/). A shader is a plain type:
//   using Varyings = ...;                        interpolated per fragment (kFloatCount<Varyings> floats)
//   using Face = ...;                            optional: computed once per triangle (flat shading), never interpolated
//   VertexOut<Varyings> vertex(uint32_t i) const;  clip-space position + varyings of vertex i
//   glm::vec3 fragment(const Varyings&, const FragmentInput&[, const Face&][, const Derivatives<Varyings>&]) const;
// The pipeline is a template over the shader: no virtual call and no mode switch per pixel.
#pragma once

#include "raster/varyings.h"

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
