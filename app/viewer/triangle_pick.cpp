#include "app/viewer/triangle_pick.h"

#include "raster/triangle_scanline.h"

#include <algorithm>

namespace app::viewer {

std::optional<PickedTriangle> pick_2d_triangle(const Scene& scene, const glm::ivec2& pixel) {
    for (std::size_t i = scene.draws.size(); i-- > 0;) {
        const auto* triangle = std::get_if<TriangleDraw>(&scene.draws[i]);
        if (!triangle) continue;
        const auto& p = triangle->p;
        if (pixel.x < std::min({p[0].x, p[1].x, p[2].x}) || pixel.x > std::max({p[0].x, p[1].x, p[2].x})) continue;
        // One row of the table is enough: TriangleScanline keeps only the rows asked for.
        const raster::TriangleScanline<float> row(p[0], p[1], p[2], 0.0f, 0.0f, 0.0f, pixel.y, pixel.y);
        if (row.empty()) continue;
        if (pixel.x < row[0].left.coordinate.x || pixel.x > row[0].right.coordinate.x) continue;
        return PickedTriangle{p, triangle->c, "draw[" + std::to_string(i) + "] triangle"};
    }
    return std::nullopt;
}

}  // namespace app::viewer
