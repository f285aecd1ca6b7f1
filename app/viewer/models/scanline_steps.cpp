#include "app/viewer/models/scanline_steps.h"

#include "raster/bresenham.h"
#include "raster/line_interpolation.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace app::viewer {

ScanlineTrace trace_scanline(const std::array<glm::ivec2, 3>& p, const std::array<raster::Color, 3>& c) {
    const auto [x_min, x_max] = std::minmax({p[0].x, p[1].x, p[2].x});
    const auto [y_min, y_max] = std::minmax({p[0].y, p[1].y, p[2].y});
    const long area = (static_cast<long>(x_max) - x_min + 1) * (static_cast<long>(y_max) - y_min + 1);
    if (area > kMaxScanlineArea)
        throw std::invalid_argument("triangle of " + std::to_string(area) + " bounding-box pixels, the step view takes at most " +
                                    std::to_string(kMaxScanlineArea));
    ScanlineTrace t;
    t.p = p;
    t.c = c;

    // Rows are indexed from the top vertex; `seen` marks those an edge has reached, as TriangleScanline does.
    std::vector<ColorRow> rows(static_cast<std::size_t>(y_max - y_min + 1));
    std::vector<bool> seen(rows.size(), false);
    for (int edge = 0; edge < 3; ++edge) {
        const glm::ivec2& a = p[edge];
        const glm::ivec2& b = p[(edge + 1) % 3];
        raster::LineDiscrete line;
        raster::bresenham(a, b, line);
        const raster::LineAlpha weight(line.front(), line.back());
        for (std::size_t k = 0; k < line.size(); ++k) {
            ScanlineEdgeStep s;
            s.edge = edge;
            s.k = static_cast<int>(k);
            s.pixel = line[k];
            s.alpha = weight(s.pixel);
            s.value = raster::interpolate(c[edge], c[(edge + 1) % 3], s.alpha);
            const std::size_t i = static_cast<std::size_t>(s.pixel.y - y_min);
            ColorRow& row = rows[i];
            const raster::ScanlineEnd<raster::Color> candidate{s.pixel, s.value};
            if (!seen[i]) {
                row = {s.pixel.y, candidate, candidate};
                seen[i] = true;
                s.update = RowUpdate::NewRow;
            } else if (s.pixel.x < row.left.coordinate.x) {
                row.left = candidate;
                s.update = RowUpdate::Left;
            } else if (s.pixel.x > row.right.coordinate.x) {
                row.right = candidate;
                s.update = RowUpdate::Right;
            } else {
                s.update = RowUpdate::Kept;
            }
            s.row_after = row;
            t.edge_steps.push_back(s);
        }
    }
    t.rows = std::move(rows);

    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const ColorRow& row = t.rows[r];
        const raster::LineAlpha weight(row.left.coordinate, row.right.coordinate);
        for (int x = row.left.coordinate.x; x <= row.right.coordinate.x; ++x) {
            ScanlineFillStep s;
            s.row = r;
            s.pixel = {x, row.y};
            s.alpha = weight(s.pixel);
            s.value = raster::interpolate(row.left.parameter, row.right.parameter, s.alpha);
            t.fill_steps.push_back(s);
        }
    }
    return t;
}

std::vector<std::optional<ColorRow>> rows_after(const ScanlineTrace& trace, std::size_t edge_steps_done) {
    std::vector<std::optional<ColorRow>> rows(trace.rows.size());
    if (trace.rows.empty()) return rows;
    const int y_min = trace.rows.front().y;
    const std::size_t done = std::min(edge_steps_done, trace.edge_steps.size());
    for (std::size_t i = 0; i < done; ++i) {
        const ScanlineEdgeStep& s = trace.edge_steps[i];
        rows[static_cast<std::size_t>(s.pixel.y - y_min)] = s.row_after;
    }
    return rows;
}

const char* row_update_name(RowUpdate update) {
    switch (update) {
        case RowUpdate::NewRow: return "new row: both ends";
        case RowUpdate::Left: return "new left end";
        case RowUpdate::Right: return "new right end";
        case RowUpdate::Kept: return "inside or tie: ends kept";
    }
    return "";
}

}  // namespace app::viewer
