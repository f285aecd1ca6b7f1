// Bresenham's line (raster/bresenham.h, bresenham_octant.h) in every octant and both directions: the handout's
// first-octant rule exactly, endpoints, 8-connectivity, closeness to the ideal line; BresenhamWalk's random access
// and its clipped index ranges, including lines far outside the image and with huge coordinates.
#include "raster/bresenham.h"
#include "raster/bresenham_octant.h"
#include "raster/error.h"
#include "tests/raster/reference_raster.h"
#include "tests/raster/test_names.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <set>
#include <vector>

namespace {

using test_names::cat;

std::vector<glm::ivec2> pixels_of(const glm::ivec2& p0, const glm::ivec2& p1) {
    raster::LineDiscrete line;
    raster::bresenham(p0, p1, line);
    return line.pixels;
}

// Every endpoint pair of a 11 x 11 neighbourhood around (-1, 2): all octants, both directions, every slope up to 10.
std::vector<std::pair<glm::ivec2, glm::ivec2>> neighbourhood_lines() {
    std::vector<glm::ivec2> points;
    for (int y = -3; y <= 7; ++y)
        for (int x = -6; x <= 4; ++x) points.push_back({x, y});
    std::vector<std::pair<glm::ivec2, glm::ivec2>> lines;
    for (const glm::ivec2& a : points)
        for (const glm::ivec2& b : points) lines.push_back({a, b});
    return lines;
}

// A pixel of the line p0 -> p1 is within half a pixel of the ideal line along the minor axis:
// |minor - ideal minor| <= 1/2, compared in exact integers as |2 (minor - m0) dmajor - 2 (major - M0) dminor| <= |dmajor|.
bool within_half_pixel(const glm::ivec2& p0, const glm::ivec2& p1, const glm::ivec2& p) {
    const std::int64_t dx = p1.x - p0.x, dy = p1.y - p0.y;
    const bool x_major = std::abs(dx) >= std::abs(dy);
    const std::int64_t d_major = x_major ? dx : dy, d_minor = x_major ? dy : dx;
    const std::int64_t major = x_major ? p.x - p0.x : p.y - p0.y, minor = x_major ? p.y - p0.y : p.x - p0.x;
    if (d_major == 0) return major == 0 && minor == 0;
    return std::abs(2 * minor * d_major - 2 * major * d_minor) <= std::abs(d_major);
}

TEST(OctantTable, SymmetriesMatchConventionsAndInvert) {
    for (int octant = 0; octant < 8; ++octant)
        for (int y = -3; y <= 3; ++y)
            for (int x = -3; x <= 3; ++x) {
                const glm::ivec2 p{x, y};
                EXPECT_EQ(raster::symmetry_octant(p, octant), reference::to_first_octant(p, octant)) << "octant " << octant;
                EXPECT_EQ(raster::symmetry_octant_inverse(p, octant), reference::from_first_octant(p, octant)) << "octant " << octant;
                EXPECT_EQ(raster::symmetry_octant_inverse(raster::symmetry_octant(p, octant), octant), p) << "octant " << octant;
            }
}

TEST(OctantTable, EveryDirectionLandsInTheFirstOctant) {
    for (const auto& [p0, p1] : neighbourhood_lines()) {
        const int octant = raster::octant_number(p0, p1);
        ASSERT_EQ(octant, reference::octant_of(p0, p1)) << p0.x << "," << p0.y << " -> " << p1.x << "," << p1.y;
        const glm::ivec2 d = raster::symmetry_octant(p1, octant) - raster::symmetry_octant(p0, octant);
        EXPECT_TRUE(0 <= d.y && d.y <= d.x) << "octant " << octant << " maps (" << (p1 - p0).x << ", " << (p1 - p0).y << ") to ("
                                            << d.x << ", " << d.y << ")";
    }
}

TEST(Bresenham, AllOctantsAndDirectionsFollowTheHandoutLoopExactly) {
    std::set<int> octants_seen;
    for (const auto& [p0, p1] : neighbourhood_lines()) {
        octants_seen.insert(reference::octant_of(p0, p1));
        ASSERT_EQ(pixels_of(p0, p1), reference::line(p0, p1))
            << "(" << p0.x << ", " << p0.y << ") -> (" << p1.x << ", " << p1.y << ")";
    }
    EXPECT_EQ(octants_seen.size(), 8u);
}

TEST(Bresenham, LinesStartAtP0EndAtP1AreEightConnectedAndHugTheIdealLine) {
    for (const auto& [p0, p1] : neighbourhood_lines()) {
        const std::vector<glm::ivec2> pixels = pixels_of(p0, p1);
        const std::string name = cat(p0, " -> ", p1);
        ASSERT_FALSE(pixels.empty()) << name;
        EXPECT_EQ(pixels.front(), p0) << name;
        EXPECT_EQ(pixels.back(), p1) << name;
        EXPECT_EQ(pixels.size(), static_cast<std::size_t>(std::max(std::abs(p1.x - p0.x), std::abs(p1.y - p0.y)) + 1)) << name;
        for (std::size_t k = 1; k < pixels.size(); ++k) {
            const glm::ivec2 step = pixels[k] - pixels[k - 1];
            EXPECT_TRUE(std::max(std::abs(step.x), std::abs(step.y)) == 1) << name << " step " << k << " is not 8-connected";
        }
        for (const glm::ivec2& p : pixels) EXPECT_TRUE(within_half_pixel(p0, p1, p)) << name << " pixel " << p.x << "," << p.y;
    }
}

TEST(Bresenham, DirectionDecidesTheMiddlePixel) {
    EXPECT_EQ(pixels_of({0, 0}, {2, 1}), (std::vector<glm::ivec2>{{0, 0}, {1, 1}, {2, 1}}));
    EXPECT_EQ(pixels_of({2, 1}, {0, 0}), (std::vector<glm::ivec2>{{2, 1}, {1, 0}, {0, 0}}));
}

TEST(Bresenham, HandoutExampleFrom5_5To12_9) {
    // e = -7, m = 8 worked by hand: y steps after x = 5, 7, 9 and 11.
    const std::vector<glm::ivec2> expected{{5, 5}, {6, 6}, {7, 6}, {8, 7}, {9, 7}, {10, 8}, {11, 8}, {12, 9}};
    EXPECT_EQ(pixels_of({5, 5}, {12, 9}), expected);
}

TEST(Bresenham, AppendsToTheGivenLine) {
    raster::LineDiscrete line;
    line.push_back({4, 5});
    raster::bresenham({0, 0}, {1, 0}, line);
    EXPECT_EQ(line.pixels, (std::vector<glm::ivec2>{{4, 5}, {0, 0}, {1, 0}}));
}

TEST(Bresenham, RejectsCoordinatesBeyondTheClassicRange) {
    raster::LineDiscrete line;
    const int too_far = raster::kMaxClassicCoordinate + 1;
    EXPECT_THROW(raster::bresenham({too_far, 0}, {0, 0}, line), raster::ContractError);
    EXPECT_THROW(raster::bresenham({0, 0}, {0, -too_far}, line), raster::ContractError);
    EXPECT_THROW(raster::BresenhamWalk({0, 0}, {too_far, 1}), raster::ContractError);
    EXPECT_NO_THROW(raster::BresenhamWalk({-raster::kMaxClassicCoordinate, 0}, {raster::kMaxClassicCoordinate, 1}));
}

TEST(ClosedFormReference, AgreesWithTheLoopOnLongLines) {
    // The closed form is what the huge-coordinate tests below trust; pin it to the e/m loop first.
    std::mt19937 random(7);
    std::uniform_int_distribution<int> coordinate(-3000, 3000);
    for (int i = 0; i < 200; ++i) {
        const glm::ivec2 p0{coordinate(random), coordinate(random)}, p1{coordinate(random), coordinate(random)};
        const std::vector<glm::ivec2> pixels = reference::line(p0, p1);
        const reference::ClosedFormLine closed(p0, p1);
        ASSERT_EQ(closed.size(), static_cast<std::int64_t>(pixels.size()));
        for (std::size_t k = 0; k < pixels.size(); ++k) ASSERT_EQ(closed.pixel(static_cast<std::int64_t>(k)), pixels[k]);
    }
}

TEST(BresenhamWalk, PixelKEqualsTheListedLine) {
    for (const auto& [p0, p1] : neighbourhood_lines()) {
        const std::vector<glm::ivec2> pixels = pixels_of(p0, p1);
        const raster::BresenhamWalk walk(p0, p1);
        ASSERT_EQ(walk.size(), static_cast<std::int64_t>(pixels.size()));
        EXPECT_EQ(walk.octant(), reference::octant_of(p0, p1));
        EXPECT_EQ(walk.front(), p0);
        EXPECT_EQ(walk.back(), p1);
        for (std::size_t k = 0; k < pixels.size(); ++k) ASSERT_EQ(walk.pixel(static_cast<std::int64_t>(k)), pixels[k]);
    }
}

struct Box {
    int x_lo, x_hi, y_lo, y_hi;
    bool contains(const glm::ivec2& p) const { return p.x >= x_lo && p.x <= x_hi && p.y >= y_lo && p.y <= y_hi; }
};

// The expected range from the full pixel list: the steps inside, which must form one interval.
raster::IndexRange filtered_range(const std::vector<glm::ivec2>& pixels, const Box& box) {
    std::vector<std::int64_t> inside;
    for (std::size_t k = 0; k < pixels.size(); ++k)
        if (box.contains(pixels[k])) inside.push_back(static_cast<std::int64_t>(k));
    if (inside.empty()) return {0, 0};
    EXPECT_EQ(inside.back() - inside.front() + 1, static_cast<std::int64_t>(inside.size())) << "the inside steps are not one interval";
    return {inside.front(), inside.back() + 1};
}

// `what` is only built when the ranges differ: the neighbourhood test compares over a million of them.
template <class What>
void expect_same_range(const raster::IndexRange& actual, const raster::IndexRange& expected, What what) {
    const bool same = expected.empty() ? actual.empty() : actual.begin == expected.begin && actual.end == expected.end;
    if (!same)
        ADD_FAILURE() << what() << ": expected [" << expected.begin << ", " << expected.end << "), got [" << actual.begin << ", "
                      << actual.end << ")";
}

Box rows(int y_lo, int y_hi) { return {std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), y_lo, y_hi}; }

TEST(BresenhamWalk, RangesEqualFilteringTheFullLineInTheNeighbourhood) {
    const std::vector<Box> boxes{{-6, 4, -3, 7}, {-2, 1, 0, 3}, {0, 0, 0, 0}, {3, 9, -9, 1}, {-20, -7, -20, 20}, {2, 1, 0, 5}};
    for (const auto& [p0, p1] : neighbourhood_lines()) {
        const std::vector<glm::ivec2> pixels = pixels_of(p0, p1);
        const raster::BresenhamWalk walk(p0, p1);
        const std::string name = cat(p0, " -> ", p1);
        for (const Box& b : boxes)
            expect_same_range(walk.range_inside(b.x_lo, b.x_hi, b.y_lo, b.y_hi), filtered_range(pixels, b),
                              [&] { return cat(name, " range_inside x ", b.x_lo, "..", b.x_hi, " y ", b.y_lo, "..", b.y_hi); });
        for (int y_lo = -4; y_lo <= 8; ++y_lo)
            for (int y_hi = y_lo - 1; y_hi <= 8; ++y_hi)
                expect_same_range(walk.range_in_rows(y_lo, y_hi), filtered_range(pixels, rows(y_lo, y_hi)),
                                  [&] { return cat(name, " range_in_rows ", y_lo, "..", y_hi); });
    }
}

TEST(BresenhamWalk, RangesOfLinesFarOutsideTheImage) {
    const Box image{0, 39, 0, 24};
    const std::vector<std::pair<glm::ivec2, glm::ivec2>> lines{
        {{-1000, 5}, {2000, 40}},   {{2000, 40}, {-1000, 5}},     {{-500, -700}, {900, 1300}}, {{20, -5000}, {25, 5000}},
        {{-3000, 30}, {3000, 26}},  {{41, -100}, {41, 100}},      {{-80, -60}, {-1, -1}},     {{100, 100}, {40, 25}},
        {{-1500, 1490}, {1500, -1510}}, {{39, 24}, {5000, 5000}}, {{-4000, 12}, {4000, 12}},  {{7, 3000}, {9, -3000}},
    };
    for (const auto& [p0, p1] : lines) {
        const std::vector<glm::ivec2> pixels = pixels_of(p0, p1);
        const raster::BresenhamWalk walk(p0, p1);
        const std::string name = cat(p0, " -> ", p1);
        for (std::size_t k = 0; k < pixels.size(); k += 37) ASSERT_EQ(walk.pixel(static_cast<std::int64_t>(k)), pixels[k]) << name;
        expect_same_range(walk.range_inside(image.x_lo, image.x_hi, image.y_lo, image.y_hi), filtered_range(pixels, image), [&] { return name; });
        expect_same_range(walk.range_in_rows(0, 24), filtered_range(pixels, rows(0, 24)), [&] { return cat(name, " rows 0..24"); });
        expect_same_range(walk.range_in_rows(12, 12), filtered_range(pixels, rows(12, 12)), [&] { return cat(name, " row 12"); });
    }
}

// Lines with coordinates around +-2^27 are too long to list (2^28 pixels): the expected range comes from the closed
// form on the few steps whose major coordinate is inside the box, since only those can be inside it.
raster::IndexRange closed_form_range(const reference::ClosedFormLine& line, const glm::ivec2& p0, const glm::ivec2& p1, const Box& box) {
    const bool x_major = std::abs(std::int64_t{p1.x} - p0.x) >= std::abs(std::int64_t{p1.y} - p0.y);
    const std::int64_t lo = x_major ? box.x_lo : box.y_lo, hi = x_major ? box.x_hi : box.y_hi;
    const std::int64_t start = x_major ? p0.x : p0.y;
    const std::int64_t direction = (x_major ? p1.x - std::int64_t{p0.x} : p1.y - std::int64_t{p0.y}) >= 0 ? 1 : -1;
    std::vector<std::int64_t> inside;
    for (std::int64_t major = lo; major <= hi; ++major) {
        const std::int64_t k = (major - start) * direction;  // the major coordinate moves by one per step
        if (k < 0 || k >= line.size()) continue;
        if (box.contains(line.pixel(k))) inside.push_back(k);
    }
    if (inside.empty()) return {0, 0};
    std::sort(inside.begin(), inside.end());
    EXPECT_EQ(inside.back() - inside.front() + 1, static_cast<std::int64_t>(inside.size()));
    return {inside.front(), inside.back() + 1};
}

TEST(BresenhamWalk, HugeCoordinatesMatchTheClosedForm) {
    constexpr int big = 1 << 27;
    const Box image{0, 39, 0, 24};
    // Through or near the image, in all eight octants and both directions.
    std::vector<std::pair<glm::ivec2, glm::ivec2>> lines{
        {{-big, -big / 2}, {big, big / 2}}, {{-big / 2, -big}, {big / 2, big}}, {{big / 3, -big}, {-big / 3, big}},
        {{big, -big / 5}, {-big, big / 5 + 24}}, {{-big, 12}, {big, 13}}, {{20, -big}, {21, big}},
        {{-big, big}, {big, -big}}, {{-big + 7, -big}, {big - 7, big}},
    };
    const std::size_t forward = lines.size();
    for (std::size_t i = 0; i < forward; ++i) lines.push_back({lines[i].second, lines[i].first});

    std::set<int> octants_seen;
    std::mt19937_64 random(11);
    for (const auto& [p0, p1] : lines) {
        const raster::BresenhamWalk walk(p0, p1);
        const reference::ClosedFormLine line(p0, p1);
        octants_seen.insert(line.octant);
        const std::string name = cat(p0, " -> ", p1);
        ASSERT_EQ(walk.size(), line.size()) << name;
        EXPECT_EQ(walk.front(), p0) << name;
        EXPECT_EQ(walk.back(), p1) << name;
        std::uniform_int_distribution<std::int64_t> step(0, line.size() - 1);
        for (int i = 0; i < 2000; ++i) {
            const std::int64_t k = step(random);
            ASSERT_EQ(walk.pixel(k), line.pixel(k)) << name << " k " << k;
        }
        const raster::IndexRange inside = walk.range_inside(image.x_lo, image.x_hi, image.y_lo, image.y_hi);
        expect_same_range(inside, closed_form_range(line, p0, p1, image), [&] { return cat(name, " range_inside"); });
        for (std::int64_t k = inside.begin; k < inside.end; ++k) EXPECT_TRUE(image.contains(walk.pixel(k))) << name;
        if (!inside.empty()) {
            if (inside.begin > 0) {
                EXPECT_FALSE(image.contains(walk.pixel(inside.begin - 1))) << name;
            }
            if (inside.end < walk.size()) {
                EXPECT_FALSE(image.contains(walk.pixel(inside.end))) << name;
            }
        }
        const raster::IndexRange in_rows = walk.range_in_rows(0, 24);
        if (!in_rows.empty()) {
            EXPECT_GE(walk.pixel(in_rows.begin).y, 0);
            EXPECT_LE(walk.pixel(in_rows.begin).y, 24);
            EXPECT_GE(walk.pixel(in_rows.end - 1).y, 0);
            EXPECT_LE(walk.pixel(in_rows.end - 1).y, 24);
            if (in_rows.begin > 0) {
                const int y = walk.pixel(in_rows.begin - 1).y;
                EXPECT_TRUE(y < 0 || y > 24) << name;
            }
            if (in_rows.end < walk.size()) {
                const int y = walk.pixel(in_rows.end).y;
                EXPECT_TRUE(y < 0 || y > 24) << name;
            }
        }
    }
    EXPECT_EQ(octants_seen.size(), 8u);
}

}  // namespace
