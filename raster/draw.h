// draw(): the pipeline's one entry point, the stages in order:
//   vertex shader -> primitive assembly -> clip (homogeneous) -> divide + viewport -> cull -> rasterize -> depth
//   -> fragment shader -> colour write.
// It is a template over the shader, so it interpolates exactly the shader's varyings. Runtime state (depth test,
// perspective correction, rasterizer) picks one instantiation per draw; nothing is decided per pixel.
// The framebuffer is cut into horizontal bands, one per thread; each band sees every triangle in submission order, so
// the image does not depend on the thread count.
#pragma once

#include "raster/bresenham.h"
#include "raster/clip.h"
#include "raster/framebuffer.h"
#include "raster/halfspace.h"
#include "raster/line_interpolation.h"
#include "raster/pipeline_state.h"
#include "raster/scanline_raster.h"
#include "raster/shader_contract.h"
#include "raster/thread_pool.h"
#include "raster/triangle_setup.h"

#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <span>
#include <functional>
#include <vector>

namespace raster {

enum class Rasterizer { Halfspace, Scanline };
enum class PolygonMode { Fill, Line, FillAndLine };

struct DrawState : PipelineState {
    Rasterizer rasterizer = Rasterizer::Halfspace;
    PolygonMode polygon_mode = PolygonMode::Fill;
    Color line_color{1.0f, 1.0f, 1.0f};
};

namespace detail {

struct NoPlanes {};

// The scanline rasterizer has no attribute planes of its own; a shader that wants derivatives gets them from these.
template <int N>
struct DerivativePlanes {
    Plane inv_w;
    std::array<Plane, N> v;
};

template <int N, class Face, Rasterizer R, bool kDerivatives>
struct Prepared {
    std::conditional_t<R == Rasterizer::Halfspace, TriangleSetup<N>, ScanlineTriangle<N>> tri;
    Face face;
    [[no_unique_address]] std::conditional_t<R == Rasterizer::Scanline && kDerivatives, DerivativePlanes<N>, NoPlanes> planes;
};

// d(P / Q) = (dP - (P / Q) dQ) / Q for a perspective-correct varying P / Q, P = v / w and Q = 1 / w both planar.
template <class V, int N>
Derivatives<V> varying_derivatives(const std::array<Plane, N>& v_planes, const Plane& inv_w, const FloatArray<V>& value, float w,
                                   bool perspective) {
    FloatArray<V> dx, dy;
    for (int k = 0; k < N; ++k) {
        dx[k] = perspective ? (v_planes[k].dx - value[k] * inv_w.dx) * w : v_planes[k].dx;
        dy[k] = perspective ? (v_planes[k].dy - value[k] * inv_w.dy) * w : v_planes[k].dy;
    }
    return {from_floats<V>(dx), from_floats<V>(dy)};
}

inline PixelRect band_of(int band, int band_count, int width, int height) {
    const int y0 = static_cast<int>(std::int64_t{height} * band / band_count);
    const int y1 = static_cast<int>(std::int64_t{height} * (band + 1) / band_count);
    return {0, y0, width, y1};
}

inline bool all_finite(const glm::vec4& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
}

// Runs body(i) for i in [0, count) on up to `threads` threads of the shared pool.
template <class Body>
void parallel_for(int count, int threads, Body&& body) {
    threads = std::max(1, std::min(threads, count));
    if (threads == 1) {
        for (int i = 0; i < count; ++i) body(i);
        return;
    }
    ThreadPool::shared(threads).run(count, threads, std::function<void(int)>(std::ref(body)));
}

// A wireframe edge: Bresenham between the pixels holding the two vertices, depth interpolated by the line weights.
template <class Plot>
void draw_edge(glm::ivec2 a, glm::ivec2 b, float za, float zb, const PixelRect& rect, Plot&& plot) {
    const BresenhamWalk walk(a, b);
    const LineAlpha alpha(walk.front(), walk.back());
    const IndexRange inside = walk.range_inside(rect.x0, rect.x1 - 1, rect.y0, rect.y1 - 1);
    for (std::int64_t k = inside.begin; k < inside.end; ++k) {
        const glm::ivec2 p = walk.pixel(k);
        plot(p.x, p.y, interpolate(za, zb, alpha(p)));
    }
}

inline glm::ivec2 pixel_of_snapped(const glm::ivec2& s) { return {s.x >> kSubpixelBits, s.y >> kSubpixelBits}; }

template <class S, Rasterizer R, bool kDepth, bool kPerspective>
DrawStats draw_impl(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, const DrawState& state,
                    Framebuffer& fb) {
    using V = typename S::Varyings;
    using Face = typename FaceOf<S>::type;
    constexpr int N = kFloatCount<V>;
    constexpr ColorWrite kWrite = color_write_of<S>();
    constexpr bool kDerivatives = WantsDerivatives<S>;
    using Item = Prepared<N, Face, R, kDerivatives>;
    const int width = fb.width(), height = fb.height();
    DrawStats stats;
    stats.triangles_in = triangles.size();
    if (width == 0 || height == 0 || triangles.empty()) return stats;

    // Vertex stage: once per vertex, shared by every triangle that uses it.
    std::vector<VertexOut<V>> vertices(vertex_count);
    constexpr int kVertexChunk = 4096;
    const int chunks = static_cast<int>((vertex_count + kVertexChunk - 1) / kVertexChunk);
    parallel_for(chunks, state.threads, [&](int c) {
        const std::uint32_t end = std::min<std::uint32_t>(vertex_count, static_cast<std::uint32_t>(c + 1) * kVertexChunk);
        for (std::uint32_t i = static_cast<std::uint32_t>(c) * kVertexChunk; i < end; ++i) vertices[i] = shader.vertex(i);
    });

    // Assembly, clipping, divide, viewport, culling and setup, in submission order.
    const GuardBand guard{kGuardBandPixels / std::max(1, width), kGuardBandPixels / std::max(1, height)};
    const PixelRect viewport{0, 0, width, height};
    std::vector<Item> prepared;
    prepared.reserve(triangles.size());
    for (const glm::uvec3& t : triangles) {
        if (t.x >= vertex_count || t.y >= vertex_count || t.z >= vertex_count) continue;
        std::array<ClipVertex<N>, kMaxClipVertices> poly;
        const std::uint32_t index[3] = {t.x, t.y, t.z};
        bool finite = true;
        for (int i = 0; i < 3; ++i) {
            poly[i] = {vertices[index[i]].pos_clip, to_floats(vertices[index[i]].varyings)};
            finite = finite && all_finite(poly[i].pos);
        }
        if (!finite) { ++stats.triangles_clipped; continue; }
        const unsigned oc0 = outcode(poly[0].pos, guard), oc1 = outcode(poly[1].pos, guard), oc2 = outcode(poly[2].pos, guard);
        if (oc0 & oc1 & oc2) { ++stats.triangles_clipped; continue; }
        int count = 3;
        // Which polygon edges are edges of the input triangle (edge k joins vertex k and k + 1); cut edges are too.
        bool clipped = false;
        if (oc0 | oc1 | oc2) {
            clipped = true;
            ++stats.triangles_clipped;
            count = clip_polygon(poly, count, oc0 | oc1 | oc2, guard);
            if (count < 3) continue;
        }
        Face face{};
        if constexpr (HasFace<S>) face = shader.face(t.x, t.y, t.z);

        std::array<WindowVertex, kMaxClipVertices> win;
        std::array<std::array<float, N>, kMaxClipVertices> vary;
        bool usable = true;
        for (int i = 0; i < count; ++i) {
            const glm::vec4& p = poly[i].pos;
            if (!(p.w > 0.0f)) { usable = false; break; }
            const double inv_w = 1.0 / static_cast<double>(p.w);
            const double x = p.x, y = p.y, z = p.z;
            win[i] = {(x * inv_w + 1.0) * 0.5 * width, (1.0 - y * inv_w) * 0.5 * height, static_cast<float>(z * inv_w * 0.5 + 0.5),
                      static_cast<float>(inv_w)};
            for (int k = 0; k < N; ++k)
                vary[i][k] = kPerspective ? static_cast<float>(static_cast<double>(poly[i].v[k]) * inv_w) : poly[i].v[k];
        }
        if (!usable) continue;

        bool any_drawn = false;
        for (int k = 1; k + 1 < count; ++k) {  // fan around vertex 0
            std::array<int, 3> id = {0, k, k + 1};
            const unsigned edge_mask = clipped ? ((k == 1 ? 1u : 0u) | 2u | (k + 2 == count ? 4u : 0u)) : 7u;
            std::array<WindowVertex, 3> w3 = {win[id[0]], win[id[1]], win[id[2]]};
            // Orientation from the rasterizer's own vertices, so that culling agrees with what would be drawn.
            double area;
            std::array<glm::ivec2, 3> classic_p{};
            if constexpr (R == Rasterizer::Halfspace) {
                std::array<std::int64_t, 3> X, Y;
                for (int i = 0; i < 3; ++i) { X[i] = snap(w3[i].x); Y[i] = snap(w3[i].y); }
                area = static_cast<double>(doubled_area(X, Y));
            } else {
                for (int i = 0; i < 3; ++i) classic_p[i] = classic_pixel(w3[i].x, w3[i].y);
                area = (w3[1].x - w3[0].x) * (w3[2].y - w3[0].y) - (w3[1].y - w3[0].y) * (w3[2].x - w3[0].x);
            }
            if (area == 0.0 || std::isnan(area)) continue;
            // Counter-clockwise in OpenGL's y-up window is counter-clockwise on screen too: a negative area in y-down.
            const bool front = area < 0.0;
            if (!front && state.cull == Cull::Back) continue;
            unsigned mask = edge_mask;
            if (front) {  // the rasterizer wants positive area: (v0, v2, v1), which swaps edges 0 and 2
                std::swap(id[1], id[2]);
                std::swap(w3[1], w3[2]);
                std::swap(classic_p[1], classic_p[2]);
                mask = (edge_mask & 2u) | ((edge_mask & 1u) << 2) | ((edge_mask & 4u) >> 2);
            }
            Item item{{}, face, {}};
            if constexpr (R == Rasterizer::Halfspace) {
                const std::array<std::array<float, N>, 3> v3 = {vary[id[0]], vary[id[1]], vary[id[2]]};
                if (!setup_triangle<N>(w3, v3, viewport, item.tri)) continue;
            } else {
                item.tri.p = classic_p;
                if constexpr (kDerivatives) {
                    const std::array<double, 3> px = {w3[0].x - w3[0].x, w3[1].x - w3[0].x, w3[2].x - w3[0].x};
                    const std::array<double, 3> py = {0.0, w3[1].y - w3[0].y, w3[2].y - w3[0].y};
                    const double det = px[1] * py[2] - py[1] * px[2];
                    item.planes.inv_w = make_plane(px, py, {w3[0].inv_w, w3[1].inv_w, w3[2].inv_w}, det);
                    for (int c = 0; c < N; ++c) item.planes.v[c] = make_plane(px, py, {vary[id[0]][c], vary[id[1]][c], vary[id[2]][c]}, det);
                }
                for (int i = 0; i < 3; ++i) {
                    item.tri.values[i].v[0] = w3[i].z;
                    item.tri.values[i].v[1] = w3[i].inv_w;
                    for (int c = 0; c < N; ++c) item.tri.values[i].v[c + 2] = vary[id[i]][c];
                }
            }
            item.tri.front_facing = front;
            item.tri.edge_mask = mask;
            prepared.push_back(item);
            any_drawn = true;
        }
        // Culled counts back faces and triangles of zero area on screen alike: neither reaches the rasterizer.
        if (any_drawn) ++stats.triangles_drawn;
        else ++stats.triangles_culled;
    }

    // Rasterization, one band per thread.
    const bool fill = state.polygon_mode != PolygonMode::Line;
    const bool lines = state.polygon_mode != PolygonMode::Fill;
    const Rgba8 line_rgba = to_rgba8(state.line_color);
    // Several bands per thread, handed out as threads free up: a band full of floor costs more than one of sky.
    constexpr int kBandRows = 16;
    const int threads = std::max(1, state.threads);
    const int bands = threads == 1 ? 1 : std::max(1, std::min(threads * 8, height / kBandRows));
    std::vector<unsigned long long> fragments(static_cast<std::size_t>(bands), 0);
    parallel_for(bands, threads, [&](int band) {
        const PixelRect rect = band_of(band, bands, width, height);
        unsigned long long shaded = 0;
        auto shade_and_write = [&](int x, int y, float z, const V& v, bool front, const Face& face, const Derivatives<V>* d) {
            float& stored = fb.depth.row(y)[static_cast<std::size_t>(x)];
            if constexpr (kDepth) {
                if (!(z < stored)) return;
            }
            const glm::vec3 c = shade_fragment(shader, v, FragmentInput{x, y, z, front}, face, d);
            Rgba8& dst = fb.color.row(y)[static_cast<std::size_t>(x)];
            if constexpr (kWrite == ColorWrite::CountInRed) {
                if (dst.r < 255) ++dst.r;
            } else {
                dst = to_rgba8(c);
            }
            if constexpr (kDepth) stored = z;
            ++shaded;
        };
        if (fill) {
            for (const auto& item : prepared) {
                const auto& tri = item.tri;
                if constexpr (R == Rasterizer::Halfspace) {
                    rasterize_halfspace(tri, rect, [&](int x, int y, float ox, float oy) {
                        FloatArray<V> f;
                        float w = 1.0f;
                        if constexpr (kPerspective && N > 0) {
                            w = 1.0f / tri.inv_w.at(ox, oy);
                            for (int k = 0; k < N; ++k) f[k] = tri.v[k].at(ox, oy) * w;
                        } else {
                            for (int k = 0; k < N; ++k) f[k] = tri.v[k].at(ox, oy);
                        }
                        if constexpr (kDerivatives) {
                            const Derivatives<V> d = varying_derivatives<V, N>(tri.v, tri.inv_w, f, w, kPerspective);
                            shade_and_write(x, y, tri.z.at(ox, oy), from_floats<V>(f), tri.front_facing, item.face, &d);
                        } else {
                            shade_and_write(x, y, tri.z.at(ox, oy), from_floats<V>(f), tri.front_facing, item.face, nullptr);
                        }
                    });
                } else {
                    rasterize_scanline(tri, rect, [&](int x, int y, const ScanlineValues<N>& values) {
                        FloatArray<V> f;
                        const float w = kPerspective ? 1.0f / values.v[1] : 1.0f;
                        for (int k = 0; k < N; ++k) f[k] = values.v[k + 2] * w;
                        if constexpr (kDerivatives) {
                            const Derivatives<V> d = varying_derivatives<V, N>(item.planes.v, item.planes.inv_w, f, w, kPerspective);
                            shade_and_write(x, y, values.v[0], from_floats<V>(f), tri.front_facing, item.face, &d);
                        } else {
                            shade_and_write(x, y, values.v[0], from_floats<V>(f), tri.front_facing, item.face, nullptr);
                        }
                    });
                }
            }
        }
        if (lines) {
            // After all fills, so that no later triangle covers an earlier one's edges. Over shading, an edge shows where
            // it is not behind the surface (a small depth tolerance, as its pixels are not the fill's pixel centres).
            const bool over_fill = fill;
            for (const auto& item : prepared) {
                const auto& tri = item.tri;
                std::array<glm::ivec2, 3> p;
                std::array<float, 3> z;
                for (int i = 0; i < 3; ++i) {
                    if constexpr (R == Rasterizer::Halfspace) { p[i] = pixel_of_snapped(tri.snapped[i]); z[i] = tri.vertex_z[i]; }
                    else { p[i] = tri.p[i]; z[i] = tri.values[i].v[0]; }
                }
                for (int e = 0; e < 3; ++e) {
                    if (!(tri.edge_mask & (1u << e))) continue;
                    draw_edge(p[e], p[(e + 1) % 3], z[e], z[(e + 1) % 3], rect, [&](int x, int y, float zl) {
                        float& stored = fb.depth.row(y)[static_cast<std::size_t>(x)];
                        if (over_fill && !(zl <= stored + 2e-3f * (1.0f - stored) + 1e-5f)) return;
                        fb.color.row(y)[static_cast<std::size_t>(x)] = line_rgba;
                    });
                }
            }
        }
        fragments[static_cast<std::size_t>(band)] = shaded;
    });
    for (unsigned long long f : fragments) stats.fragments_shaded += f;
    return stats;
}

template <class S, Rasterizer R>
DrawStats draw_with(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, const DrawState& state,
                    Framebuffer& fb) {
    const bool depth = state.depth_test;
    if (depth && state.perspective_correct) return draw_impl<S, R, true, true>(shader, vertex_count, triangles, state, fb);
    if (depth) return draw_impl<S, R, true, false>(shader, vertex_count, triangles, state, fb);
    if (state.perspective_correct) return draw_impl<S, R, false, true>(shader, vertex_count, triangles, state, fb);
    return draw_impl<S, R, false, false>(shader, vertex_count, triangles, state, fb);
}

}  // namespace detail

// Draws indexed triangles (indices into the shader's vertices [0, vertex_count)) into fb.
template <ShaderProgram S>
DrawStats draw(const S& shader, std::uint32_t vertex_count, std::span<const glm::uvec3> triangles, const DrawState& state,
               Framebuffer& fb) {
    if (state.rasterizer == Rasterizer::Scanline)
        return detail::draw_with<S, Rasterizer::Scanline>(shader, vertex_count, triangles, state, fb);
    return detail::draw_with<S, Rasterizer::Halfspace>(shader, vertex_count, triangles, state, fb);
}

}  // namespace raster
