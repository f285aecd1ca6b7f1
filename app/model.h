// A model as the loaders give it: meshes with the streams their file has, materials, textures, cameras and lights.
// Meshes are in model space with the node transform beside them; nothing here knows the rasterizer.
#pragma once

#include "raster/color.h"
#include "raster/image.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace app {

struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;   // empty, or one per position
    std::vector<glm::vec3> colors;    // empty, or one per position
    std::vector<glm::vec2> uvs;       // empty, or one per position (v = 0 at the bottom row of the texture)
    std::vector<glm::uvec3> triangles;
    std::vector<glm::uvec2> lines;    // glTF LINES / LINE_STRIP / LINE_LOOP
    std::vector<std::uint32_t> points;  // glTF POINTS
    int material = -1;                // index into Model::materials, -1 = default
    glm::mat4 world_from_model{1.0f};
};

enum class Wrap { Repeat, MirroredRepeat, ClampToEdge };
enum class Filter { Nearest, Bilinear, Trilinear };

struct TextureImage {
    std::string source;               // file path or "name.glb#image3", for messages
    raster::Image<raster::Rgba8> texels;
};

struct Material {
    std::string name;
    raster::Color base_color{1.0f, 1.0f, 1.0f};
    int base_color_texture = -1;      // index into Model::textures
    int texcoord_set = 0;
    Wrap wrap_s = Wrap::Repeat, wrap_t = Wrap::Repeat;
    Filter filter = Filter::Bilinear;
    // KHR_texture_transform: uv' = offset + rotate(rotation) * (scale * uv)
    glm::vec2 uv_offset{0.0f}, uv_scale{1.0f};
    float uv_rotation = 0.0f;
};

struct CameraDesc {
    std::string name;
    bool perspective = true;
    float yfov = 1.0f, aspect = 0.0f;  // radians; aspect 0 = the image's
    float xmag = 1.0f, ymag = 1.0f;
    float znear = 0.1f, zfar = 100.0f;
    glm::mat4 world_from_camera{1.0f};
};

struct LightDesc {
    std::string name;
    enum class Kind { Point, Directional, Spot } kind = Kind::Point;
    raster::Color color{1.0f};
    float intensity = 1.0f;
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
};

}  // namespace app
