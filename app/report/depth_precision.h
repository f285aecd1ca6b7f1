// Depth precision, measured: the smallest relative gap between two parallel quads facing the eye that a depth mode
// still draws in the right order (the back one drawn first, the front one on top on 99.9% of its pixels), for a camera
// near/far and a viewing distance. The error report prints the table; the tests hold reversed-Z to it.
#pragma once

#include "app/scene/render_settings.h"

#include <vector>

namespace app {

struct DepthPrecisionCase {
    float near_plane, far_plane, distance;
};

struct DepthPrecisionRow {
    DepthPrecisionCase at;
    // The smallest gap / distance resolved together with every larger one, over 1e-1 .. 1e-9 in 16 steps per decade;
    // 1 when even 1e-1 fails.
    double standard, reversed, reversed_infinite;
};

// Whether the front quad wins at least 99.9% of its pixels at this relative gap.
bool resolves_gap(const DepthPrecisionCase& c, DepthMode mode, bool infinite_far, double relative_gap);

// The smallest relative gap resolved, for one mode.
double smallest_resolved_gap(const DepthPrecisionCase& c, DepthMode mode, bool infinite_far);

// near/far from 0.1/100 down to 1e-4/1e6, each at two distances.
std::vector<DepthPrecisionCase> depth_precision_cases();
std::vector<DepthPrecisionRow> measure_depth_precision(const std::vector<DepthPrecisionCase>& cases);

}  // namespace app
