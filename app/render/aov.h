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

// Only the buffers `set` names are sized; the others stay empty. Where no triangle shows: depth +inf, the float
// buffers 0, the ids kNoId.
struct AovBuffers {
    AovSet set;
    raster::Image<std::uint8_t> covered;      // 1 where a triangle shows at the pixel (sample 0), 0 elsewhere; always sized
    raster::Image<float> depth;               // linear view depth: the distance from the eye along the view axis
    raster::Image<glm::vec3> normal;          // the view-space unit normal (OpenGL's view axes: x right, y up, z towards the eye)
    raster::Image<glm::vec3> position;        // the world position
    raster::Image<glm::vec2> uv;              // the mesh's texture coordinates as its file gives them; 0 without any
    raster::Image<std::uint32_t> mesh_id;     // the index in the model's meshes
    raster::Image<std::uint32_t> triangle_id; // the index in that mesh's triangles
};

// Throws, before anything is drawn, where the scene's buffers cannot be made: UsageError for a view that fills no
// triangle or tests no depth (wireframe, overdraw), InputError for more triangles than the visibility pass can number.
void check_aov_scene(const Scene& scene, const RenderSettings& settings);

// The buffers of `colour`, the frame that render_frame(scene, camera, settings) drew. Every value is of one point:
// the pixel centre, or under multisampling sample 0's position. A pixel shows a triangle where the visibility pass's
// depth there is the colour frame's; where a 2D primitive, a line or a point is in front, it shows none. Buffers in
// `out` whose size is the frame's are reused, so that frame after frame allocates nothing. `visibility`, if given,
// receives the pass's own frame: its depth, and at one sample the triangle numbers as colour.
void render_aovs(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, const raster::Framebuffer& colour,
                 AovSet set, AovBuffers& out, raster::Framebuffer* visibility = nullptr);
AovBuffers render_aovs(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, const raster::Framebuffer& colour,
                       AovSet set);

}  // namespace app
