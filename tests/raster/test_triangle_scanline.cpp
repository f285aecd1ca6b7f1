// The scanline table (raster/triangle_scanline.h) against a brute force that traces the three edges pixel by pixel:
// the handout's triangle with values 0, 1, 2, random triangles, clipped row ranges, and triangles with edges so long
// and flat that the table bisects their runs instead of walking them.
#include "raster/triangle_scanline.h"
#include "tests/raster/reference_raster.h"
#include "tests/raster/test_names.h"

#include <gtest/gtest.h>

#include <glm/vec3.hpp>

#include <map>
#include <optional>
#include <random>
#include <type_traits>

namespace {

using test_names::cat;

template <class T>
void expect_table_equals(const raster::TriangleScanline<T>& table, const std::map<int, reference::RowEnds<T>>& expected, int y_lo,
                         int y_hi, const std::string& name) {
    std::vector<std::pair<int, reference::RowEnds<T>>> rows;
    for (const auto& [y, ends] : expected)
        if (y >= y_lo && y <= y_hi) rows.push_back({y, ends});
    ASSERT_EQ(table.size(), rows.size()) << name;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& [y, ends] = rows[i];
        const raster::ScanlineRow<T>& row = table[i];
        ASSERT_EQ(row.y, y) << name << " row " << i;
        EXPECT_EQ(row.left.coordinate, ends.left) << name << " y " << y;
        EXPECT_EQ(row.right.coordinate, ends.right) << name << " y " << y;
        EXPECT_EQ(row.left.parameter, ends.left_value) << name << " y " << y;
        EXPECT_EQ(row.right.parameter, ends.right_value) << name << " y " << y;
    }
}

TEST(TriangleScanline, HandoutTriangleWithValues012) {
    const glm::ivec2 p0{15, 12}, p1{2, 17}, p2{6, 3};
    const auto table = raster::triangle_scanline_factory(p0, p1, p2, 0.0f, 1.0f, 2.0f);
    static_assert(std::is_same_v<decltype(table), const raster::TriangleScanline<float>>);
    const auto expected = reference::scanline(p0, p1, p2, 0.0f, 1.0f, 2.0f);

    ASSERT_EQ(table.size(), 15u);
    for (std::size_t i = 0; i < table.size(); ++i) EXPECT_EQ(table[i].y, 3 + static_cast<int>(i));
    expect_table_equals(table, expected, 3, 17, "handout triangle");

    // The vertex values come out exactly, each at its vertex, which is an end of its row.
    auto value_at = [&](const glm::ivec2& p) -> std::optional<float> {
        for (const auto& row : table) {
            if (row.left.coordinate == p) return row.left.parameter;
            if (row.right.coordinate == p) return row.right.parameter;
        }
        return std::nullopt;
    };
    EXPECT_EQ(value_at(p0), 0.0f);
    EXPECT_EQ(value_at(p1), 1.0f);
    EXPECT_EQ(value_at(p2), 2.0f);
    // And nowhere else: every other end lies strictly inside an edge, so its weight is strictly between 0 and 1.
    for (const auto& row : table)
        for (const auto* end : {&row.left, &row.right}) {
            if (end->coordinate == p0 || end->coordinate == p1 || end->coordinate == p2) continue;
            EXPECT_NE(end->parameter, 0.0f) << "y " << row.y;
            EXPECT_NE(end->parameter, 1.0f) << "y " << row.y;
            EXPECT_NE(end->parameter, 2.0f) << "y " << row.y;
        }
}

TEST(TriangleScanline, HandoutTriangleWithColours) {
    const glm::ivec2 p0{15, 12}, p1{2, 17}, p2{6, 3};
    const glm::vec3 red{1, 0, 0}, green{0, 1, 0}, blue{0, 0, 1};
    const auto table = raster::triangle_scanline_factory(p0, p1, p2, red, green, blue);
    static_assert(std::is_same_v<decltype(table), const raster::TriangleScanline<glm::vec3>>);
    expect_table_equals(table, reference::scanline(p0, p1, p2, red, green, blue), 3, 17, "handout triangle, colours");
}

TEST(TriangleScanline, RandomTrianglesMatchTheBruteForce) {
    std::mt19937 random(3);
    std::uniform_int_distribution<int> coordinate(-30, 30);
    for (int i = 0; i < 500; ++i) {
        const glm::ivec2 p0{coordinate(random), coordinate(random)}, p1{coordinate(random), coordinate(random)},
            p2{coordinate(random), coordinate(random)};
        const std::string name = cat("triangle ", i, ": ", p0, " ", p1, " ", p2);
        expect_table_equals(raster::TriangleScanline<float>(p0, p1, p2, 0.0f, 1.0f, 2.0f), reference::scanline(p0, p1, p2, 0.0f, 1.0f, 2.0f),
                            -100, 100, name);
    }
}

TEST(TriangleScanline, DegenerateTrianglesHaveTheirEdgeRows) {
    // A point, a horizontal segment and a vertical one: still one row per y, ends from the traced pixels.
    expect_table_equals(raster::TriangleScanline<float>({4, 4}, {4, 4}, {4, 4}, 0.0f, 1.0f, 2.0f),
                        reference::scanline<float>({4, 4}, {4, 4}, {4, 4}, 0.0f, 1.0f, 2.0f), -100, 100, "point");
    expect_table_equals(raster::TriangleScanline<float>({0, 4}, {9, 4}, {5, 4}, 0.0f, 1.0f, 2.0f),
                        reference::scanline<float>({0, 4}, {9, 4}, {5, 4}, 0.0f, 1.0f, 2.0f), -100, 100, "flat");
    expect_table_equals(raster::TriangleScanline<float>({3, 0}, {3, 9}, {3, 5}, 0.0f, 1.0f, 2.0f),
                        reference::scanline<float>({3, 0}, {3, 9}, {3, 5}, 0.0f, 1.0f, 2.0f), -100, 100, "vertical");
}

TEST(TriangleScanline, ClippedRowsEqualTheFullTableRestricted) {
    const glm::ivec2 p0{15, 12}, p1{2, 17}, p2{6, 3};
    const auto expected = reference::scanline(p0, p1, p2, 0.0f, 1.0f, 2.0f);
    for (int y_lo = 0; y_lo <= 20; ++y_lo)
        for (int y_hi = y_lo - 1; y_hi <= 20; ++y_hi)
            expect_table_equals(raster::TriangleScanline<float>(p0, p1, p2, 0.0f, 1.0f, 2.0f, y_lo, y_hi), expected, y_lo, y_hi,
                                cat("rows ", y_lo, "..", y_hi));
}

// Edges of 200000 pixels over a few rows: the table visits only the ends of each row's run (bisection); the brute
// force walks every pixel.
TEST(TriangleScanline, LongFlatEdgesTakeTheBisectionPathAndAgree) {
    struct Case {
        glm::ivec2 p0, p1, p2;
    };
    const std::vector<Case> cases{
        {{-100000, 5}, {100000, 7}, {3, 20}},  {{100000, 7}, {-100000, 5}, {3, 20}}, {{3, 20}, {-100000, 5}, {100000, 7}},
        {{-100000, 5}, {100000, 5}, {0, 6}},   {{-70000, 0}, {90000, 30}, {-70000, 1}}, {{5, -80000}, {9, 80000}, {40, 3}},
    };
    for (const Case& c : cases) {
        const std::string name = cat(c.p0, " ", c.p1, " ", c.p2);
        const auto expected = reference::scanline(c.p0, c.p1, c.p2, 0.0f, 1.0f, 2.0f);
        expect_table_equals(raster::TriangleScanline<float>(c.p0, c.p1, c.p2, 0.0f, 1.0f, 2.0f), expected, -1000000, 1000000, name);
        for (const auto& [y_lo, y_hi] : std::vector<std::pair<int, int>>{{0, 24}, {6, 6}, {-5, 5}, {7, 19}, {21, 40}, {-100, -1}})
            expect_table_equals(raster::TriangleScanline<float>(c.p0, c.p1, c.p2, 0.0f, 1.0f, 2.0f, y_lo, y_hi), expected, y_lo, y_hi,
                                cat(name, " rows ", y_lo, "..", y_hi));
    }
}

}  // namespace
