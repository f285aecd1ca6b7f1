// rendu's default pipeline (halfspace rasterizer, shaders_cpu/) against OpenGL (llvmpipe) on the same scenes:
// the same pixels covered, exactly, and the same colours up to rounding. Each case prints its figures: coverage
// mismatches, max colour difference, RMSE, PSNR, pixels that differ, and the largest depth difference.
#include "app/render/render_textured.h"
#include "app/scene/mesh_transform.h"
#include "raster/draw.h"
#include "raster/draw_batch.h"
#include "raster/multisample.h"
#include "raster/texture.h"
#include "shaders_cpu/debug_views.h"
#include "shaders_cpu/flat.h"
#include "shaders_cpu/gouraud.h"
#include "shaders_cpu/phong.h"
#include "shaders_cpu/unlit.h"
#include "tests/glref/gl_reference.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>
#include <ostream>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using glref::Shading;

// [SECTION] Meshes.

struct Mesh {
    std::vector<glm::vec3> positions, normals, colors;
    std::vector<glm::vec2> uvs;
    std::vector<std::uint32_t> indices;
};

// Unit sphere, counter-clockwise seen from outside, normals = positions.
Mesh uv_sphere(int stacks, int slices) {
    Mesh m;
    for (int i = 0; i <= stacks; ++i) {
        const float theta = glm::pi<float>() * static_cast<float>(i) / static_cast<float>(stacks);
        for (int j = 0; j <= slices; ++j) {
            const float phi = 2.0f * glm::pi<float>() * static_cast<float>(j) / static_cast<float>(slices);
            const glm::vec3 p{std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
            m.positions.push_back(p);
            m.normals.push_back(p);
            // Twice around in u (a wrap mode shows), v = 0 at the south pole.
            m.uvs.push_back({2.0f * static_cast<float>(j) / static_cast<float>(slices), 1.0f - static_cast<float>(i) / static_cast<float>(stacks)});
        }
    }
    const auto at = [slices](int i, int j) { return static_cast<std::uint32_t>(i * (slices + 1) + j); };
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            if (i > 0) m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
            if (i + 1 < stacks) m.indices.insert(m.indices.end(), {at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)});
        }
    return m;
}

// Unit cube, 4 vertices per face so that each face has its own normal.
Mesh cube() {
    Mesh m;
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int axis = 0; axis < 3; ++axis)
        for (float side : {1.0f, -1.0f}) {
            const glm::vec3 n = side * axes[axis];
            const glm::vec3 u = axes[(axis + 1) % 3] * side, v = axes[(axis + 2) % 3];
            const auto base = static_cast<std::uint32_t>(m.positions.size());
            for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                m.positions.push_back(n + c.x * u + c.y * v);
                m.normals.push_back(n);
                m.uvs.push_back(0.5f + 0.75f * c);  // [-0.25, 1.25]: the border shows the wrap mode
            }
            // u x v = n (side folded into u), so (0, 1, 2) runs counter-clockwise seen from outside.
            m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        }
    return m;
}

// A floor under the orbit, y = -0.6, 12 x 12 across in a 12 x 12 grid, uv = (x, z) / 1.5: seen from a low camera it
// recedes to the horizon, so the texture is minified over the whole range of levels. Normals up.
Mesh floor_grid() {
    Mesh m;
    constexpr int kCells = 12;
    for (int j = 0; j <= kCells; ++j)
        for (int i = 0; i <= kCells; ++i) {
            const float x = -6.0f + 12.0f * static_cast<float>(i) / kCells, z = -6.0f + 12.0f * static_cast<float>(j) / kCells;
            m.positions.push_back({x, -0.6f, z});
            m.normals.push_back({0.0f, 1.0f, 0.0f});
            m.uvs.push_back(glm::vec2(x, z) / 1.5f);
        }
    const auto at = [](int i, int j) { return static_cast<std::uint32_t>(i + (kCells + 1) * j); };
    for (int j = 0; j < kCells; ++j)
        for (int i = 0; i < kCells; ++i)  // counter-clockwise seen from above
            m.indices.insert(m.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    return m;
}

// Unshared random triangles in [-1, 1]^3 with random vertex colours: intersections, slivers, both windings.
Mesh triangle_soup(int triangle_count, unsigned seed) {
    Mesh m;
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> coordinate(-1.0f, 1.0f), channel(0.0f, 1.0f);
    for (int t = 0; t < triangle_count; ++t) {
        const glm::vec3 centre{coordinate(random), coordinate(random), coordinate(random)};
        for (int k = 0; k < 3; ++k) {
            m.positions.push_back(centre + 0.5f * glm::vec3(coordinate(random), coordinate(random), coordinate(random)));
            m.colors.push_back({channel(random), channel(random), channel(random)});
            m.indices.push_back(static_cast<std::uint32_t>(m.indices.size()));
        }
    }
    return m;
}

// Small triangles given in image coordinates (y down, pixel centres at + 0.5), one shape per 8 x 8 cell of a
// size x size target, turned into NDC (exact in float: all values are dyadic). Normals face the viewer.
Mesh probes(const std::vector<std::vector<glm::vec2>>& shapes, int size) {
    Mesh m;
    const int cells = size / 8;
    for (std::size_t k = 0; k < shapes.size(); ++k) {
        const glm::vec2 cell_origin{8.0f * static_cast<float>(k % cells), 8.0f * static_cast<float>(k / cells)};
        for (const glm::vec2& corner : shapes[k]) {
            const glm::vec2 p = cell_origin + corner;
            const float n = static_cast<float>(size);
            m.positions.push_back({2.0f * p.x / n - 1.0f, 1.0f - 2.0f * p.y / n, 0.0f});
            m.normals.push_back({0.0f, 0.0f, 1.0f});
            m.indices.push_back(static_cast<std::uint32_t>(m.indices.size()));
        }
    }
    return m;
}

constexpr float kStep = 1.0f / 256.0f;  // one step of the 8-bit sub-pixel grid

std::vector<glm::vec2> square(float left, float top, float right, float bottom) {
    return {{left, top}, {right, top}, {right, bottom}, {left, top}, {right, bottom}, {left, bottom}};
}

// Edges through pixel centres, and vertices a fraction of a step off them (test_fill_rule.cpp pins GL's answers).
Mesh pixel_centre_probes() {
    std::vector<std::vector<glm::vec2>> shapes = {
        square(1.5f, 1.5f, 5.5f, 5.5f),
        {{1.5f, 1.5f}, {5.5f, 1.5f}, {5.5f, 5.5f}},
        {{1.5f, 1.5f}, {5.5f, 5.5f}, {1.5f, 5.5f}},
        {{1.5f, 1.5f}, {5.5f, 1.5f}, {1.5f, 5.5f}},
        {{5.5f, 1.5f}, {5.5f, 5.5f}, {1.5f, 5.5f}},
        {{1.5f, 1.5f}, {1.5f, 5.5f}, {5.5f, 5.5f}},  // clockwise
    };
    std::vector<glm::vec2> fan;
    const std::vector<glm::vec2> ring = {{0.5f, 0.5f}, {4.5f, 0.5f}, {7.5f, 0.5f}, {7.5f, 4.5f},
                                         {7.5f, 7.5f}, {4.5f, 7.5f}, {0.5f, 7.5f}, {0.5f, 4.5f}};
    for (std::size_t i = 0; i < ring.size(); ++i) fan.insert(fan.end(), {{4.5f, 4.5f}, ring[i], ring[(i + 1) % ring.size()]});
    shapes.push_back(fan);
    for (float off : {-0.75f, -0.25f, 0.25f, 0.75f, 1.0f}) {
        shapes.push_back(square(1.5f, 1.5f, 5.5f + off * kStep, 5.5f));
        shapes.push_back(square(1.5f + off * kStep, 1.5f, 5.5f, 5.5f));
        shapes.push_back(square(1.5f, 1.5f + off * kStep, 5.5f, 5.5f));
        shapes.push_back(square(1.5f, 1.5f, 5.5f, 5.5f + off * kStep));
    }
    return probes(shapes, 64);
}

// Vertices exactly half a step off the grid: GL rounds them to the even step.
Mesh snap_tie_probes() {
    std::vector<std::vector<glm::vec2>> shapes;
    for (float off : {-2.5f, -1.5f, -0.5f, 0.5f, 1.5f, 2.5f}) {
        shapes.push_back(square(1.5f, 1.5f, 5.5f + off * kStep, 5.5f));
        shapes.push_back(square(1.5f + off * kStep, 1.5f, 5.5f, 5.5f));
        shapes.push_back(square(1.5f, 1.5f + off * kStep, 5.5f, 5.5f));
        shapes.push_back(square(1.5f, 1.5f, 5.5f, 5.5f + off * kStep));
    }
    // Levers: the edge from (2.5 - a, 1.5) to (2.5 + b, 5.5) passes through pixel (2, 3)'s centre iff b == a.
    for (const glm::vec2 ab : {glm::vec2(0.0f, 0.5f), glm::vec2(1.0f, 1.5f), glm::vec2(2.0f, 2.5f), glm::vec2(3.0f, 3.5f)}) {
        shapes.push_back({{2.5f - ab.x * kStep, 1.5f}, {2.5f + ab.y * kStep, 5.5f}, {0.5f, 3.5f}});
        shapes.push_back({{1.5f, 2.5f - ab.x * kStep}, {5.5f, 2.5f + ab.y * kStep}, {3.5f, 0.5f}});
    }
    return probes(shapes, 64);
}

// The default for meshes without normals, the app's own (app::compute_normals: area-weighted, docs/conventions.md);
// both renderers get the same ones.
void add_area_weighted_normals(Mesh& m) {
    app::Mesh mesh;
    mesh.positions = m.positions;
    for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) mesh.triangles.push_back({m.indices[i], m.indices[i + 1], m.indices[i + 2]});
    app::compute_normals(mesh, app::NormalWeighting::Area, app::NormalSharing::ByIndex);
    m.normals = mesh.normals;
}

Mesh colored(Mesh m) {
    m.colors.clear();
    for (const glm::vec3& p : m.positions) m.colors.push_back(glm::clamp(p * 0.5f + 0.5f, 0.0f, 1.0f));
    return m;
}

// [SECTION] Textures, built by rendu as the app builds them (raster::Texture2D with its mip chain).

// High contrast: 8 x 8 texel squares of light and dark over a colour ramp, so that a texel picked or weighed
// differently shows, and each mip level differs from the next.
raster::Texture2D checker_texture() {
    raster::Image<raster::Rgba8> image(64, 64);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool light = ((x / 8) + (y / 8)) % 2 == 0;
            const auto ramp = [](int i) { return static_cast<std::uint8_t>(i * 4); };
            image(x, y) = light ? raster::Rgba8{static_cast<std::uint8_t>(200 + x / 2), ramp(y), 230, 255}
                                : raster::Rgba8{20, static_cast<std::uint8_t>(30 + y), ramp(x), 255};
        }
    return raster::Texture2D(image);
}

// Smooth and not square, with odd-sized levels below level 2 (48 x 40, 24 x 20, 12 x 10, 6 x 5, 3 x 2, 1 x 1).
raster::Texture2D smooth_texture() {
    raster::Image<raster::Rgba8> image(48, 40);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 48; ++x) {
            const float u = static_cast<float>(x) / 48.0f, v = static_cast<float>(y) / 40.0f;
            const auto byte = [](float f) { return static_cast<std::uint8_t>(std::lround(255.0f * glm::clamp(f, 0.0f, 1.0f))); };
            image(x, y) = {byte(0.5f + 0.45f * std::sin(6.283f * u)), byte(0.5f + 0.45f * std::cos(6.283f * (u + v))), byte(v), 255};
        }
    return raster::Texture2D(image);
}

const raster::Texture2D& checker() {
    static const raster::Texture2D t = checker_texture();
    return t;
}
const raster::Texture2D& smooth() {
    static const raster::Texture2D t = smooth_texture();
    return t;
}

glref::GlTexture gl_texture(const raster::Texture2D& t, const raster::Sampler& sampler) {
    glref::GlTexture out;
    for (int l = 0; l < t.level_count(); ++l) {
        glref::GlTexture::Level level{t.width(l), t.height(l), {}};
        for (int y = 0; y < level.height; ++y)
            for (int x = 0; x < level.width; ++x) {
                const raster::Rgba8 p = t.texel_bytes(l, x, y);
                level.rgba.insert(level.rgba.end(), {p.r, p.g, p.b, p.a});
            }
        out.levels.push_back(std::move(level));
    }
    out.filter = static_cast<glref::Filter>(static_cast<int>(sampler.filter));
    const auto wrap = [](raster::TextureWrap w) { return static_cast<glref::Wrap>(static_cast<int>(w)); };
    out.wrap_s = wrap(sampler.wrap_s);
    out.wrap_t = wrap(sampler.wrap_t);
    return out;
}
static_assert(int(glref::Filter::Trilinear) == int(raster::TextureFilter::Trilinear) && int(glref::Filter::Nearest) == 0);
static_assert(int(glref::Wrap::ClampToEdge) == int(raster::TextureWrap::ClampToEdge) && int(glref::Wrap::Repeat) == 0);

// [SECTION] Cases.

struct Case {
    std::string name;
    const Mesh* mesh;
    int width, height;
    Shading shading;
    bool cull_back;
    float azimuth_deg, elevation_deg;
    bool ndc_positions = false;  // positions are NDC already: identity matrices (the pixel-centre probes)
    int samples = 1;             // > 1: multisampled on both sides, then resolved
    bool two_sided = false;      // back faces lit with the normal turned to the eye, on both sides
    const raster::Texture2D* texture = nullptr;  // given: the mesh's uvs sample it with `sampler`, on both sides
    raster::Sampler sampler{};
    bool wireframe = false;      // the wireframe view: the edges of the triangles that pass culling, white, no depth test
};

// gtest names a failing case by this instead of its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// Orbit camera (docs/conventions.md) at distance 3 around the origin, 60 degree vertical field of view.
glm::mat4 view_from_model(const Case& c) {
    if (c.ndc_positions) return glm::mat4(1.0f);
    const float az = glm::radians(c.azimuth_deg), el = glm::radians(c.elevation_deg);
    const glm::vec3 eye = 3.0f * glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
    return glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
}
glm::mat4 clip_from_view(const Case& c) {
    if (c.ndc_positions) return glm::mat4(1.0f);
    return glm::perspective(glm::radians(60.0f), static_cast<float>(c.width) / static_cast<float>(c.height), 0.1f, 100.0f);
}

struct Rendered {
    std::vector<std::uint8_t> rgba;  // top row first
    std::vector<float> depth;
};

Rendered render_gl(glref::GlReference& gl, const Case& c, glm::vec2 uv_offset = glm::vec2(0.0f)) {
    glref::GlScene scene;
    scene.width = c.width;
    scene.height = c.height;
    scene.positions = c.mesh->positions;
    scene.normals = c.mesh->normals;
    scene.colors = c.mesh->colors;
    scene.indices = c.mesh->indices;
    scene.clip_from_view = clip_from_view(c);
    scene.view_from_model = view_from_model(c);
    scene.cull_back = c.cull_back;
    scene.two_sided = c.two_sided;
    scene.shading = c.shading;
    scene.samples = c.samples;
    scene.uvs = c.mesh->uvs;
    scene.wireframe = c.wireframe;
    if (c.texture != nullptr) scene.texture = gl_texture(*c.texture, c.sampler);
    scene.uv_offset = uv_offset;
    Rendered out;
    out.rgba = gl.render(scene).rgba;
    if (c.samples == 1 && !c.wireframe) out.depth = gl.read_depth().depth;
    return out;
}

template <class S>
void draw_rendu(S shader, const Case& c, const std::vector<glm::uvec3>& triangles, const raster::RenderTarget& fb) {
    const Mesh& m = *c.mesh;
    shader.mesh = raster::MeshView{m.positions, m.normals, m.colors, {}, triangles};
    shader.transforms = shaders::Transforms::make(view_from_model(c), clip_from_view(c));
    shader.two_sided = c.two_sided;
    raster::DrawState state;
    state.cull = c.cull_back ? raster::Cull::Back : raster::Cull::None;
    if (c.shading == Shading::Overdraw) {  // as render_3d draws the overdraw view
        state.cull = raster::Cull::None;
        state.depth_test = false;
    }
    if (c.wireframe) {  // as render_3d draws the wireframe view
        state.polygon_mode = raster::PolygonMode::Line;
        state.line_color = raster::Color(1.0f);
    }
    state.rasterizer = raster::Rasterizer::Halfspace;
    raster::draw(shader, static_cast<std::uint32_t>(m.positions.size()), std::span<const glm::uvec3>(triangles), state, fb);
}

template <shaders::Albedo A>
void draw_rendu_with_albedo(const Case& c, const std::vector<glm::uvec3>& triangles, const raster::RenderTarget& fb) {
    using shaders::Specular;
    switch (c.shading) {
        case Shading::Unlit: return draw_rendu(shaders::UnlitShader<A>{}, c, triangles, fb);
        case Shading::Flat: return draw_rendu(shaders::FlatShader<A>{}, c, triangles, fb);
        case Shading::Gouraud: return draw_rendu(shaders::GouraudShader<A>{}, c, triangles, fb);
        case Shading::Phong: return draw_rendu(shaders::PhongShader<A>{}, c, triangles, fb);
        case Shading::Blinn: {
            shaders::PhongShader<A> blinn;
            blinn.specular = Specular::Blinn;
            return draw_rendu(blinn, c, triangles, fb);
        }
        case Shading::Normals: return draw_rendu(shaders::NormalsShader{}, c, triangles, fb);
        case Shading::Depth: {
            shaders::DepthShader depth;  // the handout's mapping: gray = (NDC z + 1) / 2, i.e. window depth
            depth.distance = shaders::DepthShader::ndc_z();
            depth.lo = -1.0f;
            depth.hi = 1.0f;
            return draw_rendu(depth, c, triangles, fb);
        }
        case Shading::Overdraw: return draw_rendu(shaders::OverdrawShader{}, c, triangles, fb);
    }
}

// The textured draws go through the app's own (app::add_textured): the same shader for each filter that render_3d picks.
void draw_rendu_textured(const Case& c, const std::vector<glm::uvec3>& triangles, const raster::RenderTarget& fb) {
    const Mesh& m = *c.mesh;
    app::Mesh mesh;
    mesh.positions = m.positions;
    mesh.normals = m.normals;
    mesh.colors = m.colors;
    mesh.uvs = m.uvs;
    mesh.triangles = triangles;
    const app::TexturedDraw draw{mesh, shaders::Transforms::make(view_from_model(c), clip_from_view(c)), glm::vec3(1.0f),
                                 shaders::LightingUniforms{}, shaders::TextureBinding{c.texture, c.sampler}, c.two_sided};
    raster::DrawState state;
    state.cull = c.cull_back ? raster::Cull::Back : raster::Cull::None;
    state.rasterizer = raster::Rasterizer::Halfspace;
    const auto shading = [&] {
        switch (c.shading) {
            case Shading::Unlit: return app::Shading::Unlit;
            case Shading::Flat: return app::Shading::Flat;
            case Shading::Gouraud: return app::Shading::Gouraud;
            case Shading::Blinn: return app::Shading::Blinn;
            case Shading::Phong: return app::Shading::Phong;
            default: throw std::invalid_argument(c.name + ": the debug views are not textured");
        }
    }();
    raster::DrawBatch batch(fb, 2);
    app::add_textured(draw, shading, state, batch);
    batch.submit();
}

Rendered render_rendu(const Case& c) {
    const Mesh& m = *c.mesh;
    std::vector<glm::uvec3> triangles;
    for (std::size_t i = 0; i < m.indices.size(); i += 3) triangles.push_back({m.indices[i], m.indices[i + 1], m.indices[i + 2]});
    raster::Framebuffer fb(c.width, c.height);
    fb.clear(raster::Color(0.0f));
    raster::MultisampleFramebuffer multisampled;
    if (c.samples > 1) {
        multisampled.resize(c.width, c.height, c.samples);
        multisampled.load(fb, 1);
    }
    const raster::RenderTarget target = c.samples > 1 ? multisampled.target(false) : raster::RenderTarget(fb);
    if (c.texture != nullptr) draw_rendu_textured(c, triangles, target);
    else if (m.colors.empty()) draw_rendu_with_albedo<shaders::Albedo::Uniform>(c, triangles, target);
    else draw_rendu_with_albedo<shaders::Albedo::VertexColor>(c, triangles, target);
    if (c.samples > 1) multisampled.resolve(fb, 1);
    Rendered out;
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            const raster::Rgba8 p = fb.color(x, y);
            out.rgba.insert(out.rgba.end(), {p.r, p.g, p.b, p.a});
            out.depth.push_back(fb.depth(x, y));
        }
    return out;
}

// [SECTION] Comparison.

struct Comparison {
    int covered = 0;                // pixels either renderer drew
    int only_rendu = 0, only_gl = 0;
    std::string first_mismatches;   // "(x, y) rendu|gl" for the first few
    int max_diff = 0;               // per channel, over pixels both drew
    double rmse = 0.0, psnr_db = 0.0;
    int differing = 0, beyond_tolerance = 0;
    int at_texel_edges = 0;         // nearest: pixels at a texel edge, which may take either texel (not counted beyond)
    double max_depth_diff = 0.0;
};

// 8-bit steps per channel. Both sides evaluate the same formulas in float, in another order and with llvmpipe's own
// pow/rsqrt approximations and fused multiply-adds, so a colour within about 1e-4 of a rounding boundary may land on
// either side of it: 1 step. Anything larger is a different formula.
constexpr int kTolerance = 1;
constexpr double kDepthTolerance = 2e-4;

// texel_edge: nearest sampling's pixels whose centre lies at a texel edge (below), or empty.
Comparison compare(const Case& c, const Rendered& rendu, const Rendered& gl, const std::vector<bool>& texel_edge = {}) {
    Comparison r;
    double squared_sum = 0.0;
    int channels = 0, listed = 0;
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            const std::size_t i = static_cast<std::size_t>(x + c.width * y);
            // Overdraw and the wireframe write no depth: what a renderer drew is where it wrote red.
            const bool by_count = c.shading == Shading::Overdraw || c.wireframe;
            const bool in_rendu = by_count ? rendu.rgba[4 * i] != 0 : rendu.depth[i] != 1.0f;
            const bool in_gl = by_count ? gl.rgba[4 * i] != 0 : gl.depth[i] != 1.0f;
            if (!in_rendu && !in_gl) continue;
            ++r.covered;
            if (in_rendu != in_gl) {
                (in_rendu ? r.only_rendu : r.only_gl)++;
                if (listed++ < 8) r.first_mismatches += " (" + std::to_string(x) + ", " + std::to_string(y) + ") " + (in_rendu ? "rendu" : "gl");
                continue;
            }
            if (!by_count) r.max_depth_diff = std::max(r.max_depth_diff, std::abs(double(rendu.depth[i]) - double(gl.depth[i])));
            int pixel_max = 0;
            for (int k = 0; k < 3; ++k) {
                const int d = std::abs(int(rendu.rgba[4 * i + k]) - int(gl.rgba[4 * i + k]));
                pixel_max = std::max(pixel_max, d);
                squared_sum += double(d) * d;
                ++channels;
            }
            r.max_diff = std::max(r.max_diff, pixel_max);
            if (pixel_max > 0) ++r.differing;
            if (pixel_max > kTolerance && !texel_edge.empty() && texel_edge[i]) ++r.at_texel_edges;
            else if (pixel_max > kTolerance) ++r.beyond_tolerance;
        }
    r.rmse = channels > 0 ? std::sqrt(squared_sum / channels) : 0.0;
    r.psnr_db = r.rmse > 0.0 ? 20.0 * std::log10(255.0 / r.rmse) : std::numeric_limits<double>::infinity();
    return r;
}

class VsGl : public ::testing::TestWithParam<Case> {
protected:
    static void SetUpTestSuite() {
        auto created = glref::GlReference::create();
        gl_ = created.reference.release();
        skip_reason_ = created.error;
    }
    static void TearDownTestSuite() {
        delete gl_;
        gl_ = nullptr;
    }
    void SetUp() override {
        if (gl_ == nullptr) GTEST_SKIP() << "no OpenGL reference: " << skip_reason_;
    }
    static glref::GlReference* gl_;
    static std::string skip_reason_;
};
glref::GlReference* VsGl::gl_ = nullptr;
std::string VsGl::skip_reason_;

// Nearest sampling is a step function of the texture coordinate, and each side interpolates it from its own float
// planes: a pixel centre whose coordinate lies at a texel edge may take either texel, as a colour within 1e-4 of a
// rounding boundary may take either byte. Such a pixel is one whose texel changes in OpenGL's own image when the
// texture moves by 1/128 texel either way; those are reported apart and not counted beyond the tolerance.
std::vector<bool> texel_edges(glref::GlReference& gl, const Case& c, const Rendered& at_rest) {
    if (c.texture == nullptr || c.sampler.filter != raster::TextureFilter::Nearest) return {};
    const glm::vec2 texel = 1.0f / glm::vec2(static_cast<float>(c.texture->width()), static_cast<float>(c.texture->height()));
    const Rendered ahead = render_gl(gl, c, texel / 128.0f), behind = render_gl(gl, c, -texel / 128.0f);
    std::vector<bool> edge(at_rest.rgba.size() / 4);
    for (std::size_t i = 0; i < edge.size(); ++i)
        for (std::size_t k = 0; k < 3; ++k)
            edge[i] = edge[i] || ahead.rgba[4 * i + k] != at_rest.rgba[4 * i + k] || behind.rgba[4 * i + k] != at_rest.rgba[4 * i + k];
    return edge;
}

TEST_P(VsGl, SameCoverageAndColours) {
    const Case& c = GetParam();
    const Rendered gl = render_gl(*gl_, c);
    const double gl_ms = gl_->last_draw_ms();
    const Rendered rendu = render_rendu(c);
    const Comparison r = compare(c, rendu, gl, texel_edges(*gl_, c, gl));
    std::printf("%-24s %4d x %-4d covered %6d, coverage mismatches %d (rendu only %d, gl only %d), max diff %d, "
                "RMSE %.3f, PSNR %.1f dB, %d pixels differ (%d by more than %d, %d more at texel edges), max depth diff %.3g; "
                "GL draw %.2f ms\n",
                c.name.c_str(), c.width, c.height, r.covered, r.only_rendu + r.only_gl, r.only_rendu, r.only_gl, r.max_diff,
                r.rmse, r.psnr_db, r.differing, r.beyond_tolerance, kTolerance, r.at_texel_edges, r.max_depth_diff, gl_ms);
    RecordProperty("coverage_mismatches", r.only_rendu + r.only_gl);
    RecordProperty("max_diff", r.max_diff);
    RecordProperty("differing_pixels", r.differing);
    ASSERT_GT(r.covered, 0) << "nothing drawn: the case tests nothing";
    EXPECT_EQ(r.only_rendu + r.only_gl, 0) << "coverage differs at" << r.first_mismatches;
    // Window depth is interpolated from differently set-up float planes on each side: observed within 5e-5. More
    // means the two drew different surfaces, e.g. opposite faces culled.
    EXPECT_LE(r.max_depth_diff, kDepthTolerance) << "the renderers drew different surfaces (culling? winding?)";
    if (c.texture != nullptr && c.sampler.filter == raster::TextureFilter::Trilinear) {
        // llvmpipe picks one level of detail per 2 x 2 quad, from the differences of its pixels' coordinates; rendu one
        // per pixel, from the exact derivatives (the OpenGL formula). The two blend the same levels (rendu's own,
        // uploaded) by weights a little apart: observed max 13 steps, RMSE under 1.8 where the floor recedes over every
        // level.
        EXPECT_LE(r.max_diff, 16);
        EXPECT_LE(r.rmse, 2.5);
        return;
    }
    // A handful of pixels may round differently by more than one step, e.g. where two soup triangles are nearly
    // equally deep and each renderer's depth plane picks another one: at most 0.1% of the covered pixels.
    EXPECT_LE(r.beyond_tolerance, r.covered / 1000) << "max diff " << r.max_diff;
    // Counts are integers on both sides: any difference is a fragment one side drew and the other did not.
    if (c.shading == Shading::Overdraw || c.wireframe) {
        EXPECT_EQ(r.max_diff, 0);
    }
}

const Mesh& sphere_mesh() {
    static const Mesh m = uv_sphere(24, 32);
    return m;
}
const Mesh& colored_sphere_mesh() {
    static const Mesh m = colored(uv_sphere(16, 24));
    return m;
}
const Mesh& cube_mesh() {
    static const Mesh m = cube();
    return m;
}
const Mesh& soup_mesh() {
    static const Mesh m = [] {
        Mesh soup = triangle_soup(200, 12345);
        add_area_weighted_normals(soup);
        return soup;
    }();
    return m;
}

// A wavy open sheet in the XY plane facing +Z, normals from the app's rule: seen from azimuth 160, its back.
const Mesh& sheet_mesh() {
    static const Mesh m = [] {
        Mesh sheet;
        constexpr int kCells = 12;
        for (int j = 0; j <= kCells; ++j)
            for (int i = 0; i <= kCells; ++i) {
                const float x = -1.0f + 2.0f * static_cast<float>(i) / kCells, y = -1.0f + 2.0f * static_cast<float>(j) / kCells;
                sheet.positions.push_back({x, y, 0.25f * std::sin(3.0f * x) * std::cos(2.0f * y)});
            }
        for (int j = 0; j < kCells; ++j)
            for (int i = 0; i < kCells; ++i) {
                const auto at = [](int a, int b) { return static_cast<std::uint32_t>(a + (kCells + 1) * b); };
                sheet.indices.insert(sheet.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
            }
        add_area_weighted_normals(sheet);
        return sheet;
    }();
    return m;
}

const Mesh& floor_mesh() {
    static const Mesh m = floor_grid();
    return m;
}

const Mesh& pixel_centre_mesh() {
    static const Mesh m = pixel_centre_probes();
    return m;
}
const Mesh& snap_tie_mesh() {
    static const Mesh m = snap_tie_probes();
    return m;
}

std::vector<Case> cases() {
    std::vector<Case> all;
    all.push_back({"pixel_centre_edges_64x64", &pixel_centre_mesh(), 64, 64, Shading::Unlit, false, 0.0f, 0.0f, true});
    all.push_back({"snap_ties_64x64", &snap_tie_mesh(), 64, 64, Shading::Unlit, false, 0.0f, 0.0f, true});
    const struct { const char* name; Shading shading; } shadings[] = {
        {"unlit", Shading::Unlit},     {"flat", Shading::Flat},       {"gouraud", Shading::Gouraud}, {"phong", Shading::Phong},
        {"blinn", Shading::Blinn},     {"normals", Shading::Normals}, {"depth", Shading::Depth}};
    for (const auto& s : shadings) {
        all.push_back({std::string("sphere_") + s.name + "_96x64", &sphere_mesh(), 96, 64, s.shading, true, 30.0f, 20.0f});
        all.push_back({std::string("sphere_") + s.name + "_128x128", &sphere_mesh(), 128, 128, s.shading, true, -40.0f, -10.0f});
        all.push_back({std::string("cube_") + s.name + "_128x128", &cube_mesh(), 128, 128, s.shading, true, 35.0f, 25.0f});
        all.push_back({std::string("cube_") + s.name + "_96x64", &cube_mesh(), 96, 64, s.shading, true, -20.0f, 40.0f});
        all.push_back({std::string("soup_") + s.name + "_128x128", &soup_mesh(), 128, 128, s.shading, false, 10.0f, 10.0f});
        all.push_back({std::string("colored_") + s.name + "_96x64", &colored_sphere_mesh(), 96, 64, s.shading, true, 60.0f, 30.0f});
        // Closed meshes again without culling: the depth test alone must pick the same front faces.
        all.push_back({std::string("sphere_") + s.name + "_nocull_96x64", &sphere_mesh(), 96, 64, s.shading, false, 30.0f, 20.0f});
        all.push_back({std::string("cube_") + s.name + "_nocull_128x128", &cube_mesh(), 128, 128, s.shading, false, 35.0f, 25.0f});
    }
    // Two-sided lighting: the soup turns about half its triangles away from the eye, and an open sheet shows its
    // back; both sides light a back face with its normal turned to the eye.
    for (const auto& s : shadings) {
        if (s.shading == Shading::Unlit || s.shading == Shading::Normals || s.shading == Shading::Depth) continue;
        all.push_back({std::string("soup_") + s.name + "_two_sided_128x128", &soup_mesh(), 128, 128, s.shading, false, 10.0f, 10.0f,
                       false, 1, true});
        all.push_back({std::string("sheet_") + s.name + "_two_sided_128x96", &sheet_mesh(), 128, 96, s.shading, false, 160.0f, 25.0f,
                       false, 1, true});
    }
    // Overdraw: every fragment counted, culling and depth test off; the counts must agree exactly (below).
    all.push_back({"soup_overdraw_128x128", &soup_mesh(), 128, 128, Shading::Overdraw, false, 10.0f, 10.0f});
    all.push_back({"sphere_overdraw_96x64", &sphere_mesh(), 96, 64, Shading::Overdraw, true, 30.0f, 20.0f});
    // The wireframe view: every edge of every triangle that passes culling, by OpenGL's line rule.
    all.push_back({"sphere_wireframe_128x128", &sphere_mesh(), 128, 128, Shading::Unlit, true, -40.0f, -10.0f});
    all.push_back({"sphere_wireframe_nocull_96x64", &sphere_mesh(), 96, 64, Shading::Unlit, false, 30.0f, 20.0f});
    all.push_back({"cube_wireframe_128x128", &cube_mesh(), 128, 128, Shading::Unlit, true, 35.0f, 25.0f});
    all.push_back({"soup_wireframe_128x128", &soup_mesh(), 128, 128, Shading::Unlit, false, 10.0f, 10.0f});
    all.push_back({"floor_wireframe_128x96", &floor_mesh(), 128, 96, Shading::Unlit, true, 20.0f, 60.0f});
    for (std::size_t i = all.size() - 5; i < all.size(); ++i) all[i].wireframe = true;
    // Textured, with each filter: the same texels on both sides (rendu's mip chain uploaded level by level), the wrap
    // modes at the borders, a floor receding to the horizon for the levels of detail.
    const struct { const char* name; raster::TextureFilter filter; } filters[] = {
        {"nearest", raster::TextureFilter::Nearest}, {"bilinear", raster::TextureFilter::Bilinear}, {"trilinear", raster::TextureFilter::Trilinear}};
    using raster::TextureWrap;
    for (const auto& f : filters) {
        const std::string suffix = std::string("_") + f.name;
        auto textured = [&](std::string name, const Mesh& mesh, int width, int height, Shading shading, bool cull, float azimuth,
                            float elevation, const raster::Texture2D& texture, TextureWrap wrap) {
            Case c{name + suffix, &mesh, width, height, shading, cull, azimuth, elevation};
            c.texture = &texture;
            c.sampler = {f.filter, wrap, wrap};
            all.push_back(c);
        };
        // Without mips, a texture minified many times over aliases: a pixel's colour then hangs on where exactly its
        // centre falls, which no two float pipelines agree on. The floor is for the filter that filters it.
        if (f.filter == raster::TextureFilter::Trilinear) {
            textured("floor_checker_unlit_128x96", floor_mesh(), 128, 96, Shading::Unlit, true, 20.0f, 8.0f, checker(), TextureWrap::Repeat);
            textured("floor_checker_phong_128x96", floor_mesh(), 128, 96, Shading::Phong, true, -35.0f, 15.0f, checker(), TextureWrap::Repeat);
            textured("floor_smooth_unlit_128x96", floor_mesh(), 128, 96, Shading::Unlit, true, 60.0f, 10.0f, smooth(),
                     TextureWrap::MirroredRepeat);
        }
        textured("sphere_checker_gouraud_128x128", sphere_mesh(), 128, 128, Shading::Gouraud, true, -40.0f, -10.0f, checker(),
                 TextureWrap::MirroredRepeat);
        textured("sphere_smooth_blinn_96x64", sphere_mesh(), 96, 64, Shading::Blinn, true, 30.0f, 20.0f, smooth(), TextureWrap::Repeat);
        textured("cube_checker_flat_128x128", cube_mesh(), 128, 128, Shading::Flat, true, 35.0f, 25.0f, checker(), TextureWrap::ClampToEdge);
        textured("cube_smooth_unlit_96x64", cube_mesh(), 96, 64, Shading::Unlit, true, -20.0f, 40.0f, smooth(), TextureWrap::ClampToEdge);
    }
    return all;
}

INSTANTIATE_TEST_SUITE_P(Scenes, VsGl, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) { return param_info.param.name; });

// [SECTION] Multisampling: 4 samples on both sides, resolved.

class VsGlMultisample : public VsGl {};

// rendu's 4-sample pattern is llvmpipe's: GL_SAMPLE_POSITION is y up and in [0, 1] across the pixel; rendu's is y down
// in sixteenths from the centre.
TEST_F(VsGlMultisample, FourSamplePatternIsOpenGLs) {
    const std::vector<glm::vec2> gl = gl_->sample_positions(4);
    const raster::SamplePattern& rendu = raster::standard_pattern(4);
    ASSERT_EQ(gl.size(), 4u);
    for (const glm::vec2 p : gl) {
        const glm::ivec2 sixteenths{static_cast<int>(std::lround((p.x - 0.5f) * 16.0f)), static_cast<int>(std::lround((0.5f - p.y) * 16.0f))};
        bool found = false;
        for (int s = 0; s < 4; ++s) found = found || rendu.offset[static_cast<std::size_t>(s)] == sixteenths;
        EXPECT_TRUE(found) << "GL sample (" << p.x << ", " << p.y << ") is not in rendu's pattern";
    }
}

// The resolved colours agree within 2 steps on 99.5% of the pixels either side covered: edges are where the samples
// decide, and each side shades an edge pixel at its centre from its own float planes.
class VsGlMultisampleScenes : public VsGl {};

TEST_P(VsGlMultisampleScenes, ResolvesToOpenGLsImage) {
    const Case& c = GetParam();
    const Rendered gl = render_gl(*gl_, c);
    const Rendered rendu = render_rendu(c);
    int covered = 0, within = 0, partial = 0, max_diff = 0;
    for (std::size_t i = 0; i < gl.rgba.size(); i += 4) {
        const bool in_gl = gl.rgba[i] | gl.rgba[i + 1] | gl.rgba[i + 2], in_rendu = rendu.rgba[i] | rendu.rgba[i + 1] | rendu.rgba[i + 2];
        if (!in_gl && !in_rendu) continue;
        ++covered;
        int d = 0;
        for (std::size_t k = 0; k < 3; ++k) d = std::max(d, std::abs(int(gl.rgba[i + k]) - int(rendu.rgba[i + k])));
        max_diff = std::max(max_diff, d);
        within += d <= 2;
        // An unlit white mesh on black: a grey pixel is partly covered.
        partial += c.shading == Shading::Unlit && gl.rgba[i] > 0 && gl.rgba[i] < 250;
    }
    std::printf("%-28s %4d x %-4d covered %6d, within 2/255 %6d (%.3f%%), max diff %d\n", c.name.c_str(), c.width, c.height, covered,
                within, 100.0 * within / std::max(1, covered), max_diff);
    ASSERT_GT(covered, 0);
    EXPECT_GE(within, 0.995 * covered);
    if (c.shading == Shading::Unlit) {
        EXPECT_GT(partial, 20) << "no partly covered pixels: the case does not test multisampling";
    }
}

std::vector<Case> multisample_cases() {
    std::vector<Case> all;
    for (const auto& [name, shading] : {std::pair{"unlit", Shading::Unlit}, std::pair{"gouraud", Shading::Gouraud}, std::pair{"phong", Shading::Phong}}) {
        all.push_back({std::string("sphere_") + name + "_msaa4_128x128", &sphere_mesh(), 128, 128, shading, true, -40.0f, -10.0f, false, 4});
        all.push_back({std::string("cube_") + name + "_msaa4_128x128", &cube_mesh(), 128, 128, shading, true, 35.0f, 25.0f, false, 4});
        all.push_back({std::string("soup_") + name + "_msaa4_128x128", &soup_mesh(), 128, 128, shading, false, 10.0f, 10.0f, false, 4});
    }
    return all;
}

INSTANTIATE_TEST_SUITE_P(Scenes, VsGlMultisampleScenes, ::testing::ValuesIn(multisample_cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) { return param_info.param.name; });

}  // namespace
