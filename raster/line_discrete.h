// The handout's discrete-line container: the ordered pixel positions of a line, first pixel first.
#pragma once

#include <glm/vec2.hpp>

#include <cstddef>
#include <vector>

namespace raster {

struct LineDiscrete {
    std::vector<glm::ivec2> pixels;

    void push_back(const glm::ivec2& p) { pixels.push_back(p); }
    std::size_t size() const { return pixels.size(); }
    bool empty() const { return pixels.empty(); }
    const glm::ivec2& operator[](std::size_t k) const { return pixels[k]; }
    const glm::ivec2& front() const { return pixels.front(); }
    const glm::ivec2& back() const { return pixels.back(); }
    auto begin() const { return pixels.begin(); }
    auto end() const { return pixels.end(); }
};

}  // namespace raster
