// --trace for 3D meshes (the handout's §6): each vertex through model, view, clip and NDC space to its pixel and depth,
// and the Phong terms wherever the scene's shading evaluates them (per vertex for Gouraud, per face for flat, per
// fragment for Phong and Blinn-Phong). The numbers come from the matrices and lighting functions that render_3d uses,
// so that they are the ones drawn; the viewer shows the same for the triangle under the cursor.
#pragma once

#include "app/scene/render_settings.h"
#include "app/scene/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace app {

// More triangles than this print one line instead of the vertex pipeline: the trace is for reading, not for the dino.
inline constexpr std::size_t kMaxTracedTriangles = 16;

// The handout's Phong model at one point: c = (Ka + Kd <n, uL>) c + Ks <s, t>^es white (the light's colour in place
// of white). Blinn-Phong uses <n, h> in place of <s, t>, with h = normalize(uL + t).
struct LightingStage {
    glm::vec3 position_view{0.0f};  // the lit point
    glm::vec3 normal{0.0f};         // n, unit, view space
    glm::vec3 to_light{0.0f};       // uL
    glm::vec3 to_eye{0.0f};         // t
    glm::vec3 mirrored{0.0f};       // s, uL mirrored about n (Blinn: h)
    float n_dot_l = 0.0f;           // <n, uL> clamped to [0, 1]
    float s_dot_t = 0.0f;           // <s, t> clamped (Blinn: <n, h>)
    float ambient = 0.0f;           // Ka (times its term switch)
    float diffuse = 0.0f;           // Kd <n, uL>
    float specular = 0.0f;          // Ks <s, t>^es
    glm::vec3 albedo{1.0f};         // c: material colour times vertex colour (the texture is not sampled here)
    glm::vec3 color{0.0f};          // the final colour, before the frame's 8-bit rounding
};

struct VertexStage {
    std::uint32_t index = 0;
    glm::vec3 model{0.0f};          // the mesh's own coordinates
    glm::vec3 view{0.0f};           // view_from_world * world_from_model * model
    glm::vec4 clip{0.0f};           // clip_from_view * view
    bool in_front = false;          // clip w > 0: the divide below is meaningful
    glm::vec3 ndc{0.0f};            // clip / w
    glm::dvec2 window{0.0};         // ((x + 1) / 2 W, (1 - y) / 2 H): pixels, y down
    glm::ivec2 pixel{0};            // the pixel holding the vertex (the scanline rasterizer truncates, as the handout)
    float depth = 0.0f;             // window depth (z_ndc + 1) / 2, what the z-buffer stores
    std::optional<LightingStage> lighting;  // Gouraud, Phong and Blinn-Phong: the model evaluated at the vertex
};

struct TriangleStage {
    std::size_t mesh = 0, triangle = 0;
    std::array<VertexStage, 3> vertices;
    double screen_area = 0.0;       // twice the signed area in window pixels; negative = counter-clockwise = front
    bool culled = false;
    std::optional<LightingStage> face;  // flat shading: the one evaluation at the centroid with the face normal
};

struct FragmentStage {
    glm::ivec2 pixel{0};
    std::size_t mesh = 0, triangle = 0;
    glm::dvec3 screen_weights{0.0};  // barycentric weights of the pixel centre in window space
    glm::dvec3 weights{0.0};         // the ones the varyings use: perspective-corrected unless the scene says affine
    float depth = 0.0f;              // window depth, affine in window space
    std::optional<LightingStage> lighting;  // Phong and Blinn-Phong: the model evaluated at the fragment
    glm::vec3 color{0.0f};           // the fragment's colour, before the frame's 8-bit rounding
};

// The frame's matrices, as render_3d builds them for a frame of `frame_size`.
struct FrameTransforms {
    glm::mat4 view_from_world{1.0f};
    glm::mat4 clip_from_view{1.0f};
    glm::ivec2 frame_size{1};
};
FrameTransforms frame_transforms(const CameraSettings& camera, const glm::ivec2& frame_size);

std::vector<VertexStage> trace_mesh_vertices(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings,
                                             const glm::ivec2& frame_size, std::size_t mesh);
TriangleStage trace_triangle(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings,
                             const glm::ivec2& frame_size, std::size_t mesh, std::size_t triangle);
// The front-most triangle whose projection covers the centre of `pixel`, shaded there as the scene's shading shades it
// (the texture aside). Coverage and weights are the half-space rasterizer's, at the pixel centre: the scanline one
// truncates the vertices to pixels first, so along the edges it may cover a pixel more or less.
// nullopt when no triangle covers it (or every vertex of those that do is behind the eye).
std::optional<FragmentStage> trace_fragment(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings,
                                            const glm::ivec2& frame_size, const glm::ivec2& pixel);

void print_vertex(std::ostream& out, const VertexStage& v, const std::string& indent);
void print_lighting(std::ostream& out, const LightingStage& l, Shading shading, const std::string& indent);
// One triangle's vertices and lighting, as --trace prints them: what the viewer shows for the triangle under the cursor.
void print_triangle(std::ostream& out, const TriangleStage& t, Shading shading);
// Scenes of at most kMaxTracedTriangles triangles: every mesh's vertices and triangles; more: one line per mesh.
void print_trace_3d(const Scene& scene, std::ostream& out);
// --trace-pixel: the fragment at each pixel, with the scene's camera and frame size.
void print_fragment_traces(const Scene& scene, const std::vector<glm::ivec2>& pixels, std::ostream& out);

}  // namespace app
