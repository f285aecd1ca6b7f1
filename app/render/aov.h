// The exact buffers beside the colour (--aov, docs/aov.md): each pixel's triangle, found by a visibility pass that
// draws the frame's triangles again with the colour pass's draw state, and what that triangle gives at the pixel.
#pragma once

#include "app/scene/aov_set.h"
#include "app/scene/scene.h"
#include "raster/framebuffer.h"
#include "raster/image.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>

namespace app {

// The id of a pixel that no triangle covers, in both id buffers.
inline constexpr std::uint32_t kNoId = 0xffffffffu;

// Only the buffers `set` names are sized; the others stay empty. Where no triangle covers the pixel: depth +inf, the
// float buffers 0, the ids kNoId.
struct AovBuffers {
    AovSet set;
    raster::Image<std::uint8_t> covered;      // 1 where a triangle covers the pixel (sample 0), 0 elsewhere; always sized
    raster::Image<float> depth;               // linear view depth: the distance from the eye along the view axis
    raster::Image<glm::vec3> normal;          // the view-space unit normal (OpenGL's view axes: x right, y up, z towards the eye)
    raster::Image<glm::vec3> position;        // the world position
    raster::Image<glm::vec2> uv;              // the mesh's texture coordinates as its file gives them; 0 without any
    raster::Image<std::uint32_t> mesh_id;     // the index in the model's meshes
    raster::Image<std::uint32_t> triangle_id; // the index in that mesh's triangles
};

// The buffers of the frame that render_frame(scene, camera, settings) draws at width x height. Ids and depth are those
// of the pixel centre, or under multisampling of sample 0; normal, position and uv are taken at the pixel centre on
// that triangle's plane, where the colour pass shades the pixel. `visibility`, if given, receives the visibility pass's
// frame (its depth is the colour frame's, bit for bit). Throws InputError when the frame has more triangles than the
// pass can number.
AovBuffers render_aovs(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, int width, int height, AovSet set,
                       raster::Framebuffer* visibility = nullptr);
// The same into `out`, whose buffers are reused when their size is the frame's: a frame after frame (the benchmarks, a
// program's loop) then allocates nothing.
void render_aovs(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, int width, int height, AovSet set,
                 AovBuffers& out, raster::Framebuffer* visibility = nullptr);

}  // namespace app
