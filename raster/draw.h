// draw(): the pipeline's one entry point. A sort-middle tiled renderer, every stage on every thread:
//   vertex shader (chunks of vertices) -> front end (chunks of triangles: assembly, clip, divide + viewport, cull,
//   setup, binning into 64x64 tiles) -> back end (tiles: rasterize by 8x8 blocks, depth, fragment shader, write).
// It is a template over the shader, so it interpolates exactly the shader's varyings. Runtime state (depth test,
// perspective correction, rasterizer) picks one instantiation per draw; nothing is decided per pixel.
// Each tile walks its triangles in submission order, so the image does not depend on the thread count.
//
// This header only declares the pipeline of a shader: raster/draw_job.h defines it, and each shader's pipeline is
// compiled once, in the files that shaders_cpu/CMakeLists.txt lists (docs/build.md says why). A program that draws
// with a shader no such file instantiates fails to link, rather than compiling the pipeline again.
#pragma once

#include "raster/multisample.h"
#include "raster/pipeline_state.h"
#include "raster/shader_contract.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <span>

namespace raster {

enum class PolygonMode { Fill, Line, FillAndLine };

struct DrawState : PipelineState {
    Rasterizer rasterizer = Rasterizer::Halfspace;
    PolygonMode polygon_mode = PolygonMode::Fill;
    Color line_color{1.0f, 1.0f, 1.0f};
};

// A draw set up and waiting to run, with its own copy of the shader and its own scratch. It runs in three stages, each
// a list of independent tasks: vertices, then the front end and binning, then the tiles. A stage may start once every
// task of the stage before it is done; draw() runs one draw's stages, a batch (draw_batch.h) runs the stages of all its
// draws together.
class PreparedDraw {
public:
    virtual ~PreparedDraw() = default;
    virtual int vertex_tasks() const = 0;
    virtual void vertex_task(int) const = 0;
    virtual int front_tasks() const = 0;
    virtual void front_task(int) const = 0;
    virtual int tile_tasks() const = 0;
    virtual void tile_task(int) const = 0;
    // Whether any of the draw's triangles reach tile t (after the front end): the target's TileHooks run only there.
    virtual bool reaches_tile(int t) const = 0;
    virtual const RenderTarget& target() const = 0;
    // After the last stage.
    virtual DrawStats stats() const = 0;

    // The three stages on up to `threads` threads.
    DrawStats run(int threads) const;
};

// Sets up a draw of indexed triangles (indices into the shader's vertices [0, vertex_count)) into a framebuffer, or
// into the samples of a multisampled one (multisample.h). The triangles and whatever the shader points to (its mesh,
// its texture) must stay alive until it has run.
template <ShaderProgram S>
std::unique_ptr<PreparedDraw> prepare_draw(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles,
                                           const DrawState& state, const RenderTarget& target, int threads);

// Draws indexed triangles into a framebuffer, or into the samples of a multisampled one.
template <ShaderProgram S>
DrawStats draw(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, const DrawState& state,
               const RenderTarget& target) {
    const int threads = std::max(1, state.threads);
    return prepare_draw(shader, vertex_count, triangles, state, target, threads)->run(threads);
}

}  // namespace raster
