// Non-owning views of a mesh's streams. A shader reads only the streams it needs; an absent stream is empty.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <span>

namespace raster {

struct MeshView {
    std::span<const glm::vec3> positions;
    std::span<const glm::vec3> normals;
    std::span<const glm::vec3> colors;
    std::span<const glm::vec2> uvs;
    std::span<const glm::uvec3> triangles;
};

}  // namespace raster
