// --trace: what the handout's code prints for each 2D primitive. A line gives its discrete pixels with their
// interpolation weights, colours and depths; a triangle gives its scanline table, one row per y with the left and right
// ends and their values: the scene's `values` as plain numbers when it has them, else colours (and depth).
#pragma once

#include "app/scene/scene.h"

#include <iosfwd>

namespace app {

void print_trace(const Scene& scene, std::ostream& out);

}  // namespace app
