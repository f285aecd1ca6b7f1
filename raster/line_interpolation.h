// The handout's line interpolation weights: alpha_k = |p_k - p_0| / |p_last - p_0|, the straight distance from the
// first pixel (not the path length), computed in float exactly as the original code does. A one-pixel line has [0].
#pragma once

#include "raster/line_discrete.h"

#include <cmath>
#include <vector>

namespace raster {

class LineAlpha {
public:
    LineAlpha(const glm::ivec2& first, const glm::ivec2& last) : first_(first) {
        const float dx = static_cast<float>(last.x) - static_cast<float>(first.x);
        const float dy = static_cast<float>(last.y) - static_cast<float>(first.y);
        length_ = std::sqrt(dx * dx + dy * dy);
    }
    float operator()(const glm::ivec2& p) const {
        if (length_ == 0.0f) return 0.0f;
        const float dx = static_cast<float>(p.x) - static_cast<float>(first_.x);
        const float dy = static_cast<float>(p.y) - static_cast<float>(first_.y);
        return std::sqrt(dx * dx + dy * dy) / length_;
    }

private:
    glm::ivec2 first_;
    float length_ = 0.0f;
};

struct LineInterpolationParameter {
    std::vector<float> alpha;

    LineInterpolationParameter() = default;
    explicit LineInterpolationParameter(const LineDiscrete& line) {
        if (line.empty()) return;
        const LineAlpha weight(line.front(), line.back());
        alpha.reserve(line.size());
        for (const glm::ivec2& p : line) alpha.push_back(weight(p));
    }
    std::size_t size() const { return alpha.size(); }
    float operator[](std::size_t k) const { return alpha[k]; }
};

// (1 - alpha) a + alpha b, in the handout's operation order so that results match it bit for bit.
template <class T>
T interpolate(const T& a, const T& b, float alpha) {
    return (1.0f - alpha) * a + alpha * b;
}

}  // namespace raster
