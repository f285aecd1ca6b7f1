// Multisampling: N samples per pixel, each with its own colour and depth. A triangle's coverage and depth are tested
// at every sample; it is shaded once per pixel it covers (at the pixel centre, as OpenGL does without centroid
// sampling), and that colour goes to the samples it won. Sample shading instead shades each sample at its own
// position (supersampling). A box filter resolves the samples to one colour per pixel.
#pragma once

#include "raster/framebuffer.h"
#include "raster/pipeline_state.h"
#include "raster/tile_hooks.h"
#include "raster/tiles.h"
#include "raster/triangle_setup.h"

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace raster {

inline constexpr int kMaxSamples = 16;

// Sample positions in sixteenths of a pixel from its centre, y down (x + 0.5 + dx / 16, y + 0.5 + dy / 16). Sixteenths
// are whole sub-pixel steps (8 bits), so moving an edge function to a sample is exact.
struct SamplePattern {
    int count = 1;
    std::array<glm::ivec2, kMaxSamples> offset{};
};

// The patterns for 1, 2, 4, 8 and 16 samples. The 4-sample one is OpenGL's on llvmpipe, as GL_SAMPLE_POSITION gives it
// (y up there, so Direct3D's standard pattern mirrored here), held to it and to llvmpipe's 4x images in tests/glref.
// The others are Direct3D's standard patterns. Other counts are not valid.
const SamplePattern& standard_pattern(int count);
bool is_valid_sample_count(int count);

// Where a draw writes: one framebuffer per sample, or samples that live tile by tile in the hooks' buffers
// (MultisampleFramebuffer::begin_tiles). A single framebuffer is a one-sample target.
struct RenderTarget {
    std::span<Framebuffer> planes;  // each sample's whole frame; empty when the samples live tile by tile
    int width = 0, height = 0;
    int sample_count = 1;
    const SamplePattern* pattern = &standard_pattern(1);
    bool sample_shading = false;
    TileHooks* hooks = nullptr;  // what the back end does around each tile it draws in (tile_hooks.h), if anything

    RenderTarget(Framebuffer& fb, TileHooks* tile_hooks = nullptr)  // NOLINT: a framebuffer is the common target
        : planes(&fb, 1), width(fb.width()), height(fb.height()), hooks(tile_hooks) {}
    RenderTarget(std::span<Framebuffer> p, const SamplePattern& sp, bool per_sample, TileHooks* tile_hooks = nullptr)
        : planes(p), width(p[0].width()), height(p[0].height()), sample_count(static_cast<int>(p.size())), pattern(&sp),
          sample_shading(per_sample), hooks(tile_hooks) {}
    // Samples that only the hooks hold, a tile at a time (tile_planes).
    RenderTarget(int w, int h, const SamplePattern& sp, bool per_sample, TileHooks& tile_hooks)
        : width(w), height(h), sample_count(sp.count), pattern(&sp), sample_shading(per_sample), hooks(&tile_hooks) {}

    int samples() const { return sample_count; }
    bool has_whole_planes() const { return !planes.empty(); }
    Framebuffer& first() const { return planes[0]; }  // has_whole_planes()
    void begin_tile(int tile) const {
        if (hooks) hooks->begin_tile(tile);
    }
    void end_tile(int tile) const {
        if (hooks) hooks->end_tile(tile);
    }
    std::optional<float> depth_bound(int tile) const { return hooks ? hooks->depth_bound(tile) : std::nullopt; }
    // Tile `tile`'s samples as its back end reaches them, between begin_tile and end_tile, all of one layout (stride
    // and origin); `storage` holds the views of whole planes.
    std::span<const PlaneView> tile_planes(int tile, std::array<PlaneView, kMaxSamples>& storage) const {
        const std::size_t n = static_cast<std::size_t>(sample_count);
        if (const PlaneView* held = hooks ? hooks->tile_planes(tile) : nullptr) return {held, n};
        for (std::size_t k = 0; k < n; ++k) storage[k] = PlaneView(planes[k]);
        return {storage.data(), n};
    }
};

// The samples of a multisampled frame, and its resolve. Either all at once: load(), draws, resolve(); or tile by tile:
// begin(), draws, resolve(), where each tile is loaded when a draw first reaches it and resolved when a submission
// is done with it, so that a frame reads and writes its samples once, in cache, and a tile no draw reaches costs
// nothing. Between begin() and resolve(), the single framebuffer is not to be changed but by resolve, and only the
// tiles drawn hold their samples (load_all() loads the rest).
//
// begin_tiles() goes further, for a frame of one submission of filled triangles whose samples nothing reads
// afterwards: a tile's samples live only while the submission draws it, in a buffer of one tile per thread that stays
// in cache, and the frame-sized planes are neither allocated nor touched.
class MultisampleFramebuffer final : public TileHooks {
public:
    // count: 1, 2, 4, 8 or 16 (is_valid_sample_count).
    void resize(int width, int height, int count);
    int samples() const { return tile_local_ ? count_ : static_cast<int>(planes_.size()); }
    // Every sample takes the pixel's colour and depth from `single` (what was drawn before multisampling began).
    void load(const Framebuffer& single, int threads);
    // The same, tile by tile as draws reach the tiles, and each tile resolved into `single` when a submission is done
    // with it (its TileHooks).
    void begin(Framebuffer& single);
    // Samples tile by tile, as above, that exist only while the submission draws each tile (resize() is not needed).
    // A tile reached again after its resolve, a line or point, or the scanline rasterizer is a ContractError: they
    // need begin()'s whole planes. With `cleared`, the frame starts as Framebuffer::clear would leave it: `single` is
    // neither cleared nor read, the samples start from that colour and depth, and resolve() clears the tiles no draw
    // reached. Each pixel of `single` is then written once, by its tile's resolve.
    void begin_tiles(Framebuffer& single, int count, std::optional<ClearedFrame> cleared = std::nullopt);
    // Loads every tile not loaded yet: before drawing what reaches the samples other than through a submission's
    // tiles (lines and points), or reading every plane.
    void load_all(int threads);
    // The box filter: each pixel's colour is the mean of its samples (rounded); its depth is sample 0's. After begin(),
    // `single` must be begin's, and only the tiles drawn since their last resolve are resolved.
    void resolve(Framebuffer& single, int threads);
    RenderTarget target(bool sample_shading);
    const Framebuffer& plane(int s) const;

    void begin_tile(int tile) override;
    void end_tile(int tile) override;
    const PlaneView* tile_planes(int tile) const override;
    std::optional<float> depth_bound(int tile) const override;

private:
    enum class TileState : std::uint8_t { Unloaded, Drawn, Resolved };
    std::array<PlaneView, kMaxSamples> plane_views();
    void start(Framebuffer& single, int width, int height);

    std::vector<Framebuffer> planes_;
    Framebuffer* single_ = nullptr;  // begin()'s, until resolve()
    TileGrid grid_{0, 0};            // single_'s tiles
    std::vector<TileState> tiles_;
    bool tile_local_ = false;               // begin_tiles()'s
    int count_ = 1;                         // begin_tiles()'s samples
    std::vector<const PlaneView*> held_;    // begin_tiles(): each tile's samples while it is drawn
    std::optional<ClearedFrame> cleared_;   // begin_tiles()'s
};

// A sample's offset from the pixel centre in sub-pixel steps.
inline glm::ivec2 subpixel_offset(const SamplePattern& p, int s) {
    constexpr int kStep = kSubpixelScale / 16;
    return p.offset[static_cast<std::size_t>(s)] * kStep;
}

// A plane moved so that its value at a pixel centre is its value at the sample: f(x + dx, y + dy).
inline Plane plane_at_offset(const Plane& p, glm::vec2 d) {
    return {p.f0 + p.dx * d.x + p.dy * d.y, p.dx, p.dy};
}
inline DepthPlane plane_at_offset(const DepthPlane& p, glm::vec2 d) {
    return {plane_at_offset(static_cast<const Plane&>(p), d), p.lo, p.hi};
}

// A triangle's setup whose edge functions and planes, at each pixel centre, are those at sample s: the ordinary
// rasterizer and fragment stage then draw that sample (sample shading).
template <int N>
TriangleSetup<N> setup_at_sample(const TriangleSetup<N>& s, const SamplePattern& pattern, int sample) {
    TriangleSetup<N> r = s;
    const glm::ivec2 d = subpixel_offset(pattern, sample);
    // E(P + d) = a (Px + dx) + b (Py + dy) + c: exact in the integers.
    for (int e = 0; e < 3; ++e) r.edge_c[e] += std::int64_t{s.edge_a[e]} * d.x + std::int64_t{s.edge_b[e]} * d.y;
    const glm::vec2 df = glm::vec2(d) / static_cast<float>(kSubpixelScale);
    r.z = plane_at_offset(s.z, df);
    r.inv_w = plane_at_offset(s.inv_w, df);
    for (int k = 0; k < N; ++k) r.v[k] = plane_at_offset(s.v[k], df);
    return r;
}

}  // namespace raster
