// Draws a scene's 3D models into a framebuffer: picks the shader type from the settings once per mesh, then hands it
// to the templated pipeline (raster/draw.h).
#pragma once

#include "app/scene/render_settings.h"
#include "app/scene/scene.h"
#include "raster/draw.h"
#include "raster/framebuffer.h"
#include "raster/mesh_view.h"
#include "raster/multisample.h"
#include "raster/tile_clear.h"
#include "shaders_cpu/lighting.h"

#include <glm/mat4x4.hpp>

#include <optional>

namespace app {

// The shaders' lighting uniforms for a frame: the settings' Phong coefficients, term mask and light, the light placed
// in view space (the headlight at the eye).
shaders::LightingUniforms lighting_uniforms(const RenderSettings& settings, const glm::mat4& view_from_world);

// What the shaders read of a mesh.
raster::MeshView mesh_view(const Mesh& mesh);
// The culling a mesh's triangles get: the frame's, or none for a double-sided material.
raster::Cull mesh_cull(const Model& model, const Mesh& mesh, raster::Cull frame_cull);

// The draw state the settings give every mesh's filled triangles: culling, interpolation, threads, rasterizer, depth.
raster::DrawState draw_state(const RenderSettings& settings);

// Where a frame's triangles are drawn: `frame` itself, or for msaa > 1 the samples, begun on `frame` (they start from
// what it holds, and are resolved into it by finish). The samples are this thread's, kept from frame to frame and
// shared by every pass it draws, so each pass must be finished before the next begins.
// SampleStorage::Tiles is for a pass of one submission of filled triangles by the halfspace rasterizer whose samples
// nothing reads but the resolve: each tile's samples then live in a per-thread buffer of one tile, in cache, while it
// is drawn (MultisampleFramebuffer::begin_tiles).
enum class SampleStorage { WholeFrame, Tiles };
struct FrameTarget {
    raster::MultisampleFramebuffer* samples = nullptr;  // null at one sample
    raster::TileClear* tile_clear = nullptr;            // one sample, SampleStorage::Tiles and a cleared start
    raster::RenderTarget target;
    // After the pass's last submission: the samples resolved into `frame`, or the tiles no draw reached cleared.
    void finish(raster::Framebuffer& frame, int threads) const;
};
// `cleared`: the frame is to start cleared to that. A pass by tiles then clears each tile as a draw first reaches it,
// in cache (raster::TileClear), or starts the samples held by tiles from it: `frame` is not cleared first.
FrameTarget begin_frame_target(raster::Framebuffer& frame, int msaa, bool sample_shading, SampleStorage storage,
                               std::optional<raster::ClearedFrame> cleared = std::nullopt);

// The scene's meshes over `frame`; with `clear`, over the frame cleared to that colour and the far depth first.
FrameStats render_3d(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, raster::Framebuffer& frame,
                     std::optional<raster::Color> clear = std::nullopt);

}  // namespace app
