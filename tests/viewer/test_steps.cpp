// The step models of the step-by-step windows against the algorithms they explain: every Bresenham step list must
// draw exactly raster::bresenham's pixels with the handout's error terms, and every scanline step list must build
// raster::TriangleScanline's table and fill exactly raster::draw_triangle's pixels.
#include "app/viewer/models/bresenham_steps.h"
#include "app/viewer/models/scanline_steps.h"
#include "raster/bresenham.h"
#include "raster/bresenham_octant.h"
#include "raster/drawer.h"
#include "raster/triangle_scanline.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace {

using app::viewer::BresenhamTrace;
using app::viewer::RowUpdate;
using app::viewer::ScanlineTrace;
using app::viewer::trace_bresenham;
using app::viewer::trace_scanline;

std::vector<glm::ivec2> pixels_of(const BresenhamTrace& t) {
    std::vector<glm::ivec2> out;
    for (const auto& s : t.steps) out.push_back(s.pixel);
    return out;
}

TEST(BresenhamSteps, HandoutExampleStepByStep) {
    // bresenham({5, 5}, {12, 9}) from the handout: dx = 7, dy = 4, m = 8, e starts at -7.
    const BresenhamTrace t = trace_bresenham({5, 5}, {12, 9});
    EXPECT_EQ(t.octant, 0);
    EXPECT_EQ(t.dx, 7);
    EXPECT_EQ(t.dy, 4);
    EXPECT_EQ(t.m, 8);
    EXPECT_EQ(t.e_initial, -7);
    const std::vector<glm::ivec2> expected = {{5, 5}, {6, 6}, {7, 6}, {8, 7}, {9, 7}, {10, 8}, {11, 8}, {12, 9}};
    EXPECT_EQ(pixels_of(t), expected);
    const std::vector<int> e_before = {-7, -13, -5, -11, -3, -9, -1, -7};
    // The last step still runs the update, after its pixel: it changes nothing drawn.
    const std::vector<bool> y_steps = {true, false, true, false, true, false, true, true};
    ASSERT_EQ(t.steps.size(), 8u);
    for (std::size_t k = 0; k < t.steps.size(); ++k) {
        EXPECT_EQ(t.steps[k].e_before, e_before[k]) << "step " << k;
        EXPECT_EQ(t.steps[k].y_steps, y_steps[k]) << "step " << k;
    }
}

TEST(BresenhamSteps, SamePixelsAsRasterBresenhamInEveryOctant) {
    for (int x0 = -4; x0 <= 4; ++x0)
        for (int y0 = -4; y0 <= 4; ++y0)
            for (int x1 = -4; x1 <= 4; ++x1)
                for (int y1 = -4; y1 <= 4; ++y1) {
                    const glm::ivec2 p0{x0, y0}, p1{x1, y1};
                    raster::LineDiscrete line;
                    raster::bresenham(p0, p1, line);
                    const BresenhamTrace t = trace_bresenham(p0, p1);
                    ASSERT_EQ(pixels_of(t), line.pixels) << "(" << x0 << "," << y0 << ") -> (" << x1 << "," << y1 << ")";
                    EXPECT_EQ(t.octant, raster::octant_number(p0, p1));
                }
}

TEST(BresenhamSteps, ErrorTermsFollowTheFirstOctantLoop) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> coordinate(-60, 60);
    for (int trial = 0; trial < 500; ++trial) {
        const glm::ivec2 p0{coordinate(rng), coordinate(rng)}, p1{coordinate(rng), coordinate(rng)};
        const BresenhamTrace t = trace_bresenham(p0, p1);
        ASSERT_GE(t.dx, t.dy);
        ASSERT_GE(t.dy, 0);
        ASSERT_EQ(t.steps.size(), static_cast<std::size_t>(t.dx) + 1);
        EXPECT_EQ(t.steps.front().pixel, p0);
        EXPECT_EQ(t.steps.back().pixel, p1);
        EXPECT_EQ(t.steps.front().first_octant, t.p0_first_octant);
        EXPECT_EQ(t.steps.back().first_octant, t.p1_first_octant);
        int e = t.e_initial;
        for (std::size_t k = 0; k < t.steps.size(); ++k) {
            const auto& s = t.steps[k];
            EXPECT_EQ(s.e_before, e);
            EXPECT_EQ(s.e_plus_m, s.e_before + t.m);
            EXPECT_EQ(s.y_steps, s.e_plus_m >= 0);
            EXPECT_EQ(s.e_after, s.e_plus_m - (s.y_steps ? 2 * t.dx : 0));
            EXPECT_EQ(s.pixel, raster::symmetry_octant_inverse(s.first_octant, t.octant));
            if (k > 0) {
                const auto& previous = t.steps[k - 1];
                EXPECT_EQ(s.first_octant.x, previous.first_octant.x + 1);
                EXPECT_EQ(s.first_octant.y, previous.first_octant.y + (previous.y_steps ? 1 : 0));
            }
            e = s.e_after;
        }
    }
}

TEST(BresenhamSteps, DirectionChangesTheMiddlePixel) {
    // docs/conventions.md, "Bresenham lines": (0,0)->(2,1) and (2,1)->(0,0) do not pass through the same middle pixel.
    EXPECT_NE(trace_bresenham({0, 0}, {2, 1}).steps[1].pixel, trace_bresenham({2, 1}, {0, 0}).steps[1].pixel);
}

TEST(BresenhamSteps, OnePixelLine) {
    const BresenhamTrace t = trace_bresenham({3, 4}, {3, 4});
    ASSERT_EQ(t.steps.size(), 1u);
    EXPECT_EQ(t.steps[0].pixel, glm::ivec2(3, 4));
}

TEST(BresenhamSteps, SymmetryTextMatchesTheMaps) {
    EXPECT_EQ(app::viewer::symmetry_text(0), "(x, y) -> (x, y)");
    EXPECT_EQ(app::viewer::symmetry_text(1), "(x, y) -> (y, x)");
    EXPECT_EQ(app::viewer::symmetry_text(2), "(x, y) -> (y, -x)");
    EXPECT_EQ(app::viewer::inverse_symmetry_text(2), "(x, y) -> (-y, x)");
    EXPECT_EQ(app::viewer::symmetry_text(5), "(x, y) -> (-y, -x)");
    EXPECT_EQ(app::viewer::inverse_symmetry_text(6), "(x, y) -> (y, -x)");
    EXPECT_EQ(app::viewer::symmetry_text(7), "(x, y) -> (x, -y)");
}

TEST(BresenhamSteps, RefusesLinesTooLongToShow) {
    EXPECT_THROW(trace_bresenham({0, 0}, {app::viewer::kMaxBresenhamSteps + 5, 0}), std::invalid_argument);
    EXPECT_THROW(trace_bresenham({0, 0}, {raster::kMaxClassicCoordinate + 1, 0}), std::invalid_argument);
}

// Question 13: the raw first-octant loop, right in the first octant and wrong elsewhere.
std::vector<glm::ivec2> raw_pixels(const app::viewer::RawFirstOctantTrace& t) {
    std::vector<glm::ivec2> out;
    for (const auto& s : t.steps) out.push_back(s.pixel);
    return out;
}

TEST(BresenhamSteps, WithoutSymmetryTheFirstOctantIsRight) {
    const auto raw = app::viewer::trace_without_symmetry({5, 5}, {12, 9});
    EXPECT_EQ(raw_pixels(raw), pixels_of(trace_bresenham({5, 5}, {12, 9})));
    EXPECT_TRUE(raw.wrong.empty());
    EXPECT_TRUE(raw.missing.empty());
}

TEST(BresenhamSteps, WithoutSymmetryOtherOctantsGoWrong) {
    // Octant 4, the handout's line backwards: x never runs from 12 down to 5, nothing is drawn.
    const auto backwards = app::viewer::trace_without_symmetry({12, 9}, {5, 5});
    EXPECT_TRUE(backwards.steps.empty());
    EXPECT_TRUE(backwards.wrong.empty());
    EXPECT_EQ(backwards.missing, pixels_of(trace_bresenham({12, 9}, {5, 5})));
    // Octant 1 (steep): y steps once per x at most, so the line runs at 45 degrees and stops at (9, 9), short of (9, 15).
    const auto steep = app::viewer::trace_without_symmetry({5, 5}, {9, 15});
    EXPECT_EQ(raw_pixels(steep), (std::vector<glm::ivec2>{{5, 5}, {6, 6}, {7, 7}, {8, 8}, {9, 9}}));
    EXPECT_EQ(steep.wrong, (std::vector<glm::ivec2>{{6, 6}, {7, 7}, {8, 8}, {9, 9}}));
    EXPECT_EQ(steep.missing.size(), 10u) << "11 pixels on the line, only p0 drawn";
    // Octant 7 (y up): m = 2 dy < 0, e never reaches 0, y never moves: a flat line on p0's row.
    const auto upwards = app::viewer::trace_without_symmetry({5, 9}, {12, 5});
    ASSERT_EQ(upwards.steps.size(), 8u);
    for (const auto& step : upwards.steps) EXPECT_EQ(step.pixel.y, 9);
    EXPECT_EQ(upwards.wrong.size(), 7u) << "only p0 is on the line";
    EXPECT_EQ(upwards.missing.size(), 7u);
}

// [scanline]

void expect_rows_equal(const raster::ScanlineRow<raster::Color>& a, const raster::ScanlineRow<raster::Color>& b) {
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.left.coordinate, b.left.coordinate) << "row " << a.y;
    EXPECT_EQ(a.right.coordinate, b.right.coordinate) << "row " << a.y;
    EXPECT_EQ(a.left.parameter, b.left.parameter) << "row " << a.y;    // bit for bit: same operations, same order
    EXPECT_EQ(a.right.parameter, b.right.parameter) << "row " << a.y;
}

void check_against_raster(const std::array<glm::ivec2, 3>& p, const std::array<raster::Color, 3>& c) {
    const ScanlineTrace t = trace_scanline(p, c);
    const raster::TriangleScanline<raster::Color> table(p[0], p[1], p[2], c[0], c[1], c[2]);
    ASSERT_EQ(t.rows.size(), table.size());
    for (std::size_t i = 0; i < t.rows.size(); ++i) expect_rows_equal(t.rows[i], table[i]);

    // Filling the steps' pixels paints exactly what draw_triangle paints.
    const int w = 72, h = 72;
    raster::ColorImage expected(w, h, raster::Color(0.5f)), painted(w, h, raster::Color(0.5f));
    raster::draw_triangle(expected, p[0], p[1], p[2], c[0], c[1], c[2]);
    for (const auto& s : t.fill_steps)
        if (painted.contains(s.pixel.x, s.pixel.y)) painted(s.pixel.x, s.pixel.y) = s.value;
    EXPECT_TRUE(painted == expected);

    // The table replayed to the end of the edge phase is the finished table.
    const auto rows = app::viewer::rows_after(t, t.edge_steps.size());
    ASSERT_EQ(rows.size(), t.rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        ASSERT_TRUE(rows[i].has_value());
        expect_rows_equal(*rows[i], t.rows[i]);
    }
    std::size_t new_rows = 0;
    for (const auto& s : t.edge_steps) new_rows += s.update == RowUpdate::NewRow;
    EXPECT_EQ(new_rows, t.rows.size());
}

TEST(ScanlineSteps, HandoutTriangle) {
    const std::array<glm::ivec2, 3> p = {glm::ivec2{15, 12}, glm::ivec2{2, 17}, glm::ivec2{6, 3}};
    check_against_raster(p, {raster::Color{1, 0, 0}, raster::Color{0, 1, 0}, raster::Color{0, 0, 1}});
    const ScanlineTrace t = trace_scanline(p, {raster::Color{1, 0, 0}, raster::Color{0, 1, 0}, raster::Color{0, 0, 1}});
    EXPECT_EQ(t.rows.front().y, 3);
    EXPECT_EQ(t.rows.back().y, 17);
    EXPECT_EQ(t.edge_steps.front().update, RowUpdate::NewRow);
    EXPECT_EQ(t.edge_steps.front().pixel, p[0]);
    EXPECT_EQ(t.edge_steps.front().value, raster::Color(1, 0, 0));
}

// The step window carries typed numbers as greys (v, v, v): every channel of the table is then the table of the
// numbers alone, bit for bit.
TEST(ScanlineSteps, NumbersRideInEveryChannel) {
    const std::array<glm::ivec2, 3> p = {glm::ivec2{15, 12}, glm::ivec2{2, 17}, glm::ivec2{6, 3}};
    const ScanlineTrace t = trace_scanline(p, {raster::Color(0.0f), raster::Color(1.0f), raster::Color(2.0f)});
    const raster::TriangleScanline<float> numbers(p[0], p[1], p[2], 0.0f, 1.0f, 2.0f);
    ASSERT_EQ(t.rows.size(), numbers.size());
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(t.rows[i].left.parameter[c], numbers[i].left.parameter) << "row " << numbers[i].y;
            EXPECT_EQ(t.rows[i].right.parameter[c], numbers[i].right.parameter) << "row " << numbers[i].y;
        }
    }
    EXPECT_EQ(t.rows.front().left.parameter.r, 2.0f) << "row 3 is the vertex (6,3), value 2";
    EXPECT_EQ(t.rows.back().left.parameter.r, 1.0f) << "row 17 starts at the vertex (2,17), value 1";
}

TEST(ScanlineSteps, RandomTrianglesMatchRaster) {
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> coordinate(-5, 70);
    std::uniform_real_distribution<float> channel(0.0f, 1.0f);
    for (int trial = 0; trial < 200; ++trial) {
        std::array<glm::ivec2, 3> p;
        std::array<raster::Color, 3> c;
        for (int i = 0; i < 3; ++i) {
            p[static_cast<std::size_t>(i)] = {coordinate(rng), coordinate(rng)};
            c[static_cast<std::size_t>(i)] = {channel(rng), channel(rng), channel(rng)};
        }
        SCOPED_TRACE(testing::Message() << "trial " << trial);
        check_against_raster(p, c);
    }
}

TEST(ScanlineSteps, TableGrowsStepByStep) {
    const ScanlineTrace t = trace_scanline({glm::ivec2{0, 0}, glm::ivec2{6, 3}, glm::ivec2{2, 8}},
                                           {raster::Color{1, 0, 0}, raster::Color{0, 1, 0}, raster::Color{0, 0, 1}});
    const auto none = app::viewer::rows_after(t, 0);
    for (const auto& row : none) EXPECT_FALSE(row.has_value());
    const auto first = app::viewer::rows_after(t, 1);
    EXPECT_TRUE(first.front().has_value());
    EXPECT_EQ(first.front()->left.coordinate, glm::ivec2(0, 0));
    // Each step leaves its own row as the step says.
    for (std::size_t i = 0; i < t.edge_steps.size(); ++i) {
        const auto rows = app::viewer::rows_after(t, i + 1);
        const auto& s = t.edge_steps[i];
        const auto& row = rows[static_cast<std::size_t>(s.pixel.y - t.rows.front().y)];
        ASSERT_TRUE(row.has_value());
        EXPECT_EQ(row->left.coordinate, s.row_after.left.coordinate);
        EXPECT_EQ(row->right.coordinate, s.row_after.right.coordinate);
        if (s.update == RowUpdate::Left) {
            EXPECT_EQ(row->left.coordinate, s.pixel);
        }
        if (s.update == RowUpdate::Right) {
            EXPECT_EQ(row->right.coordinate, s.pixel);
        }
    }
}

TEST(ScanlineSteps, DegenerateTriangleIsOnePixel) {
    const ScanlineTrace t = trace_scanline({glm::ivec2{4, 4}, glm::ivec2{4, 4}, glm::ivec2{4, 4}},
                                           {raster::Color{1, 1, 1}, raster::Color{1, 1, 1}, raster::Color{1, 1, 1}});
    ASSERT_EQ(t.rows.size(), 1u);
    ASSERT_EQ(t.fill_steps.size(), 1u);
    EXPECT_EQ(t.fill_steps[0].pixel, glm::ivec2(4, 4));
    EXPECT_EQ(t.step_count(), t.edge_steps.size() + 1);
}

TEST(ScanlineSteps, RefusesTrianglesTooLargeToShow) {
    EXPECT_THROW(trace_scanline({glm::ivec2{0, 0}, glm::ivec2{4000, 0}, glm::ivec2{0, 4000}}, {}), std::invalid_argument);
}

}  // namespace
