// The handout's scanline fill of a 2D triangle as a list of steps, for the step-by-step view. Phase 1 traces the
// edges p0->p1, p1->p2, p2->p0 pixel by pixel and says how each pixel changed its row's left/right ends; phase 2 fills
// each row from left to right with the interpolated colour. Pure data, no UI: tests check it against raster's
// TriangleScanline and draw_triangle.
#pragma once

#include "raster/color.h"
#include "raster/triangle_scanline.h"

#include <glm/vec2.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace app::viewer {

using ColorRow = raster::ScanlineRow<raster::Color>;

enum class RowUpdate {
    NewRow,  // first pixel seen on this row: it is both ends
    Left,    // strictly left of the row's left end: replaces it
    Right,   // strictly right of the row's right end: replaces it
    Kept,    // between the ends, or a tie: the first pixel traced stays
};

struct ScanlineEdgeStep {
    int edge = 0;              // 0: p0->p1, 1: p1->p2, 2: p2->p0
    int k = 0;                 // pixel index along the edge's Bresenham line
    glm::ivec2 pixel{0};
    float alpha = 0.0f;        // the handout's weight on the edge: |p_k - p_0| / |p_last - p_0|
    raster::Color value{0.0f}; // (1 - alpha) c_start + alpha c_end
    RowUpdate update = RowUpdate::Kept;
    ColorRow row_after;        // the row's ends once this pixel is taken into account
};

struct ScanlineFillStep {
    std::size_t row = 0;       // index into ScanlineTrace::rows
    glm::ivec2 pixel{0};
    float alpha = 0.0f;        // weight between the row's left and right ends
    raster::Color value{0.0f};
};

struct ScanlineTrace {
    std::array<glm::ivec2, 3> p{};
    std::array<raster::Color, 3> c{};
    std::vector<ScanlineEdgeStep> edge_steps;
    std::vector<ColorRow> rows;                // the finished table, rows in increasing y
    std::vector<ScanlineFillStep> fill_steps;  // rows in increasing y, each from left to right

    std::size_t step_count() const { return edge_steps.size() + fill_steps.size(); }
};

// Largest triangle the step model accepts (bounding-box pixels): one step is stored per traced or filled pixel.
inline constexpr long kMaxScanlineArea = 1L << 18;

// Throws std::invalid_argument when the triangle's bounding box exceeds kMaxScanlineArea pixels.
ScanlineTrace trace_scanline(const std::array<glm::ivec2, 3>& p, const std::array<raster::Color, 3>& c);

// The table as it stands after the first `edge_steps_done` edge steps, one entry per row of the finished table
// (empty where no edge has reached that row yet).
std::vector<std::optional<ColorRow>> rows_after(const ScanlineTrace& trace, std::size_t edge_steps_done);

const char* row_update_name(RowUpdate update);

}  // namespace app::viewer
