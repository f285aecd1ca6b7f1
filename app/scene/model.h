// A model as the loaders give it: meshes with the streams their file has, materials, textures, cameras and lights.
// Meshes are in model space with the node transform beside them; nothing here knows the rasterizer.
// Texture coordinates everywhere follow docs/conventions.md, "Texture space" (v = 0 at the bottom row); the glTF
// loader flips its v.
#pragma once

#include "raster/color.h"
#include "raster/image.h"
#include "raster/texture.h"

#include <glm/mat2x2.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace app {

// Front faces are counter-clockwise seen from outside (OpenGL, glTF). Every index is < positions.size(); the
// loaders check it. normals, when present, have unit length.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;   // empty, or one per position
    std::vector<glm::vec3> colors;    // empty, or one per position (linear RGB)
    std::vector<glm::vec2> uvs;       // empty, or one per position (v = 0 at the bottom row of the texture)
    std::vector<glm::uvec3> triangles;
    std::vector<glm::uvec2> lines;    // glTF LINES / LINE_STRIP / LINE_LOOP, OBJ `l`
    std::vector<std::uint32_t> points;  // glTF POINTS, OBJ `p`
    int material = -1;                // index into Model::materials, -1 = default
    // A negative determinant mirrors the mesh, and its front faces become clockwise in world space (glTF's rule;
    // apply_transform swaps corners instead when it bakes such a matrix).
    glm::mat4 world_from_model{1.0f};
};

using Wrap = raster::TextureWrap;
using Filter = raster::TextureFilter;

// A number no other texture content has had in this process: what texture caches key on.
inline std::uint64_t next_texture_version() {
    static std::atomic<std::uint64_t> next{1};
    return next.fetch_add(1, std::memory_order_relaxed);
}

struct TextureImage {
    std::string source;               // file path or "name.glb#image3", for messages
    raster::Image<raster::Rgba8> texels;  // top row first, as the file stores it
    bool srgb = true;                 // colour bytes are sRGB-encoded (base colour maps are, in glTF and in practice)
    // Every TextureImage starts with a version of its own and a copy keeps it (same texels); code that edits the
    // texels of an image already drawn calls changed(), so that caches build its texture again.
    std::uint64_t version = next_texture_version();
    void changed() { version = next_texture_version(); }
};

struct Material {
    std::string name;
    raster::Color base_color{1.0f, 1.0f, 1.0f};  // linear; multiplies the texture and the vertex colours
    float opacity = 1.0f;             // glTF baseColorFactor alpha
    int base_color_texture = -1;      // index into Model::textures
    int texcoord_set = 0;             // which TEXCOORD_n the loader put in Mesh::uvs
    Wrap wrap_s = Wrap::Repeat, wrap_t = Wrap::Repeat;
    Filter filter = Filter::Bilinear;
    bool double_sided = false;        // glTF doubleSided: draw back faces too
    // Texture transform in rendu's uv convention (v up): uv' = offset + R(rotation) * (scale * uv), R rotating
    // counter-clockwise. The glTF loader converts KHR_texture_transform (defined with v down) into this form.
    glm::vec2 uv_offset{0.0f}, uv_scale{1.0f};
    float uv_rotation = 0.0f;

    bool has_uv_transform() const { return uv_offset != glm::vec2(0.0f) || uv_scale != glm::vec2(1.0f) || uv_rotation != 0.0f; }
    // The linear part of transform_uv, R(rotation) diag(scale) (glm is column-major).
    glm::mat2 uv_matrix() const {
        const float c = std::cos(uv_rotation), s = std::sin(uv_rotation);
        return glm::mat2(c * uv_scale.x, s * uv_scale.x, -s * uv_scale.y, c * uv_scale.y);
    }
    glm::vec2 transform_uv(glm::vec2 uv) const {
        const glm::vec2 s = uv_scale * uv;
        const float c = std::cos(uv_rotation), n = std::sin(uv_rotation);
        return uv_offset + glm::vec2(c * s.x - n * s.y, n * s.x + c * s.y);
    }
    raster::Sampler sampler() const { return {filter, wrap_s, wrap_t}; }
};

// The camera looks down its local -Z with +Y up (glTF, OpenGL); world_from_camera places it.
struct CameraDesc {
    std::string name;
    bool perspective = true;
    float yfov = 1.0f, aspect = 0.0f;  // radians; aspect 0 = the image's
    float xmag = 1.0f, ymag = 1.0f;    // orthographic half extents
    float znear = 0.1f, zfar = 100.0f;  // zfar 0 = infinite (glTF perspective without zfar)
    glm::mat4 world_from_camera{1.0f};
};

// KHR_lights_punctual: lights shine down their local -Z; world_from_light places them.
struct LightDesc {
    std::string name;
    enum class Kind { Point, Directional, Spot } kind = Kind::Point;
    raster::Color color{1.0f};
    float intensity = 1.0f;           // candela (point, spot) or lux (directional)
    float range = 0.0f;               // 0 = infinite
    float inner_cone = 0.0f, outer_cone = 0.7853982f;  // spot only, radians
    glm::mat4 world_from_light{1.0f};
};

struct Model {
    std::string source;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<TextureImage> textures;
    std::vector<CameraDesc> cameras;
    std::vector<LightDesc> lights;
    std::vector<std::string> warnings;

    // The mesh's material, or null for the default (white, one-sided, untextured).
    const Material* material_of(const Mesh& mesh) const {
        return mesh.material >= 0 && mesh.material < static_cast<int>(materials.size()) ? &materials[static_cast<std::size_t>(mesh.material)]
                                                                                       : nullptr;
    }
    raster::Color base_color_of(const Mesh& mesh) const {
        const Material* m = material_of(mesh);
        return m ? m->base_color : raster::Color(1.0f);
    }
    bool double_sided(const Mesh& mesh) const {
        const Material* m = material_of(mesh);
        return m && m->double_sided;
    }
    // The material when it maps a base colour texture and the mesh has uvs to map it with; null otherwise.
    const Material* textured_material(const Mesh& mesh) const {
        const Material* m = material_of(mesh);
        if (!m || mesh.uvs.size() != mesh.positions.size()) return nullptr;
        return m->base_color_texture >= 0 && m->base_color_texture < static_cast<int>(textures.size()) ? m : nullptr;
    }
};

}  // namespace app
