// What llvmpipe covers when a triangle's edges or vertices fall exactly on pixel centres, observed and pinned here,
// so rendu's halfspace rasterizer can be held to the same rule. Coordinates are rendu's image coordinates:
// pixel (x, y) has its centre at (x + 0.5, y + 0.5), y down, row 0 at the top of the view (glReadPixels flipped).
#include "tests/glref/gl_reference.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using glref::GlReference;

constexpr int kSize = 8;
constexpr float kSubpixel = 1.0f / 256.0f;  // one step of an 8-bit sub-pixel grid

class FillRule : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        auto created = GlReference::create();
        reference_ = created.reference.release();
        skip_reason_ = created.error;
    }
    static void TearDownTestSuite() {
        delete reference_;
        reference_ = nullptr;
    }
    void SetUp() override {
        if (reference_ == nullptr) GTEST_SKIP() << "no OpenGL reference: " << skip_reason_;
    }

    // Draws triangles given in image coordinates on an 8 x 8 target (orthographic identity projection) and
    // returns the covered pixels as rows of '#' (drawn) and '.' (not drawn), top row first.
    static std::string coverage(const std::vector<glm::vec2>& corners) {
        glref::GlScene scene;
        scene.width = kSize;
        scene.height = kSize;
        for (const glm::vec2& p : corners) {
            // Image to NDC: x right, y down in the image, y up in NDC. Exact in float for these dyadic values.
            scene.positions.push_back({2.0f * p.x / kSize - 1.0f, 1.0f - 2.0f * p.y / kSize, 0.0f});
            scene.indices.push_back(static_cast<std::uint32_t>(scene.indices.size()));
        }
        const glref::Image image = reference_->render(scene);
        std::string rows;
        for (int y = 0; y < kSize; ++y) {
            for (int x = 0; x < kSize; ++x) rows += image.rgba[4 * (x + kSize * y)] != 0 ? '#' : '.';
            rows += '\n';
        }
        return rows;
    }
    static std::string reversed_coverage(std::vector<glm::vec2> corners) {
        for (std::size_t i = 0; i + 2 < corners.size(); i += 3) std::swap(corners[i + 1], corners[i + 2]);
        return coverage(corners);
    }

    static GlReference* reference_;
    static std::string skip_reason_;
};

GlReference* FillRule::reference_ = nullptr;
std::string FillRule::skip_reason_;

// The square between the centres of pixels (1, 1) and (5, 5), as two triangles.
const std::vector<glm::vec2> kUpperRight = {{1.5f, 1.5f}, {5.5f, 1.5f}, {5.5f, 5.5f}};
const std::vector<glm::vec2> kLowerLeft = {{1.5f, 1.5f}, {5.5f, 5.5f}, {1.5f, 5.5f}};

// 1, 2, 3, 4 in x and 2, 3, 4, 5 in y: the left and the bottom edge are in, the right and the top edge are out.
const char* const kSquare =
    "........\n"
    "........\n"
    ".####...\n"
    ".####...\n"
    ".####...\n"
    ".####...\n"
    "........\n"
    "........\n";

TEST_F(FillRule, SquareKeepsItsLeftAndBottomEdges) {
    std::vector<glm::vec2> square = kUpperRight;
    square.insert(square.end(), kLowerLeft.begin(), kLowerLeft.end());
    EXPECT_EQ(coverage(square), kSquare);
}

// The diagonal from (1.5, 1.5) to (5.5, 5.5) is a left edge of the upper-right triangle (drawn) and a right edge of
// the lower-left one (not drawn): each of its pixels is drawn once.
TEST_F(FillRule, SharedDiagonalBelongsToTheTriangleOnItsRight) {
    EXPECT_EQ(coverage(kUpperRight),
              "........\n"
              "........\n"
              "..###...\n"
              "...##...\n"
              "....#...\n"
              "........\n"
              "........\n"
              "........\n");
    EXPECT_EQ(coverage(kLowerLeft),
              "........\n"
              "........\n"
              ".#......\n"
              ".##.....\n"
              ".###....\n"
              ".####...\n"
              "........\n"
              "........\n");
}

// The other diagonal, from (5.5, 1.5) to (1.5, 5.5): a right edge of the upper-left triangle, a left edge of
// the lower-right one.
TEST_F(FillRule, AntiDiagonalBelongsToTheTriangleOnItsRight) {
    EXPECT_EQ(coverage({{1.5f, 1.5f}, {5.5f, 1.5f}, {1.5f, 5.5f}}),
              "........\n"
              "........\n"
              ".###....\n"
              ".##.....\n"
              ".#......\n"
              "........\n"
              "........\n"
              "........\n");
    EXPECT_EQ(coverage({{5.5f, 1.5f}, {5.5f, 5.5f}, {1.5f, 5.5f}}),
              "........\n"
              "........\n"
              "....#...\n"
              "...##...\n"
              "..###...\n"
              ".####...\n"
              "........\n"
              "........\n");
}

TEST_F(FillRule, WindingDoesNotChangeCoverage) {
    for (const auto& triangle : {kUpperRight, kLowerLeft}) EXPECT_EQ(reversed_coverage(triangle), coverage(triangle));
}

// Eight triangles around the centre of pixel (4, 4), every edge through pixel centres: each pixel drawn at most once,
// and together the whole square from (0.5, 0.5) to (7.5, 7.5) less its top row and right column.
TEST_F(FillRule, FanDrawsEveryPixelOnce) {
    const glm::vec2 hub{4.5f, 4.5f};
    const std::vector<glm::vec2> ring = {{0.5f, 0.5f}, {4.5f, 0.5f}, {7.5f, 0.5f}, {7.5f, 4.5f},
                                         {7.5f, 7.5f}, {4.5f, 7.5f}, {0.5f, 7.5f}, {0.5f, 4.5f}};
    std::string union_rows(kSize * (kSize + 1), '.');
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const std::string one = coverage({hub, ring[i], ring[(i + 1) % ring.size()]});
        for (std::size_t k = 0; k < one.size(); ++k) {
            if (one[k] == '\n') {
                union_rows[k] = '\n';
            } else if (one[k] == '#') {
                EXPECT_EQ(union_rows[k], '.') << "pixel (" << k % (kSize + 1) << ", " << k / (kSize + 1)
                                              << ") drawn twice, again by triangle " << i;
                union_rows[k] = '#';
            }
        }
    }
    EXPECT_EQ(union_rows,
              "........\n"
              "#######.\n"
              "#######.\n"
              "#######.\n"
              "#######.\n"
              "#######.\n"
              "#######.\n"
              "#######.\n");
}

// [SECTION] Vertex snapping: positions are rounded to 1/256 pixel, ties to even, before the edge test.

// The square with one edge moved off the pixel centres.
std::vector<glm::vec2> square_with_right_edge_at(float x) {
    return {{1.5f, 1.5f}, {x, 1.5f}, {x, 5.5f}, {1.5f, 1.5f}, {x, 5.5f}, {1.5f, 5.5f}};
}
std::vector<glm::vec2> square_with_left_edge_at(float x) {
    return {{x, 1.5f}, {5.5f, 1.5f}, {5.5f, 5.5f}, {x, 1.5f}, {5.5f, 5.5f}, {x, 5.5f}};
}
std::vector<glm::vec2> square_with_top_edge_at(float y) {
    return {{1.5f, y}, {5.5f, y}, {5.5f, 5.5f}, {1.5f, y}, {5.5f, 5.5f}, {1.5f, 5.5f}};
}

const char* const kSquareWithColumn5 =
    "........\n"
    "........\n"
    ".#####..\n"
    ".#####..\n"
    ".#####..\n"
    ".#####..\n"
    "........\n"
    "........\n";
const char* const kSquareWithoutColumn1 =
    "........\n"
    "........\n"
    "..###...\n"
    "..###...\n"
    "..###...\n"
    "..###...\n"
    "........\n"
    "........\n";
const char* const kSquareWithRow1 =
    "........\n"
    ".####...\n"
    ".####...\n"
    ".####...\n"
    ".####...\n"
    ".####...\n"
    "........\n"
    "........\n";

// Without snapping, a right edge 1/1024 px past the centres would take them in; snapped, it is back on them.
// 3/1024 px rounds to one step, 1/256, and takes them in; so the grid is no coarser than 1/256.
TEST_F(FillRule, RightEdgeSnapsToEighthBitSubpixels) {
    EXPECT_EQ(coverage(square_with_right_edge_at(5.5f + 0.25f * kSubpixel)), kSquare);
    EXPECT_EQ(coverage(square_with_right_edge_at(5.5f + 0.75f * kSubpixel)), kSquareWithColumn5);
    EXPECT_EQ(coverage(square_with_right_edge_at(5.5f + kSubpixel)), kSquareWithColumn5);
    EXPECT_EQ(coverage(square_with_right_edge_at(5.5f - 0.25f * kSubpixel)), kSquare);
}

// 1/512 px is half a step: a finer grid (9 bits or more) would keep it off the centres and draw column 5.
// On 8 bits it is a tie and rounds to the even step, the centre (centres are at multiples of 256 steps).
TEST_F(FillRule, HalfStepOffCentreRoundsBackOntoIt) {
    EXPECT_EQ(coverage(square_with_right_edge_at(5.5f + 0.5f * kSubpixel)), kSquare);
    EXPECT_EQ(coverage(square_with_right_edge_at(5.5f - 0.5f * kSubpixel)), kSquare);
    EXPECT_EQ(coverage(square_with_left_edge_at(1.5f + 0.5f * kSubpixel)), kSquare);
    EXPECT_EQ(coverage(square_with_left_edge_at(1.5f - 0.5f * kSubpixel)), kSquare);
    EXPECT_EQ(coverage(square_with_top_edge_at(1.5f - 0.5f * kSubpixel)), kSquare);
    EXPECT_EQ(coverage(square_with_top_edge_at(1.5f + 0.5f * kSubpixel)), kSquare);
}

TEST_F(FillRule, LeftAndTopEdgesSnapToo) {
    EXPECT_EQ(coverage(square_with_left_edge_at(1.5f + 0.25f * kSubpixel)), kSquare);
    EXPECT_EQ(coverage(square_with_left_edge_at(1.5f + 0.75f * kSubpixel)), kSquareWithoutColumn1);
    EXPECT_EQ(coverage(square_with_top_edge_at(1.5f - 0.25f * kSubpixel)), kSquare);
    EXPECT_EQ(coverage(square_with_top_edge_at(1.5f - 0.75f * kSubpixel)), kSquareWithRow1);
}

// Ties go to the even step, neither always down nor always up. The edge from (2.5 - a, 1.5) to (2.5 + b, 5.5) crosses
// the row of pixel (2, 3) at x = 2.5 + (b - a) / 2; the third corner is to its left, so the edge is a right edge:
// pixel (2, 3) is drawn iff b > a (b = a puts its centre on the edge). b is set half a step off the grid.
TEST_F(FillRule, TiesRoundToEven) {
    auto lever = [](float a_steps, float b_steps) {
        return coverage({{2.5f - a_steps * kSubpixel, 1.5f}, {2.5f + b_steps * kSubpixel, 5.5f}, {0.5f, 3.5f}});
    };
    auto pixel_2_3 = [](const std::string& rows) { return rows[2 + (kSize + 1) * 3]; };
    struct Tie {
        float a_steps, b_steps, even_steps;
        char pixel_2_3;
    };
    // Rounding half down would draw none of the four, half up all of them; half to even draws exactly these.
    for (const Tie& tie : {Tie{0.0f, 0.5f, 0.0f, '.'}, Tie{1.0f, 1.5f, 2.0f, '#'}, Tie{2.0f, 2.5f, 2.0f, '.'},
                           Tie{3.0f, 3.5f, 4.0f, '#'}}) {
        const std::string rows = lever(tie.a_steps, tie.b_steps);
        EXPECT_EQ(pixel_2_3(rows), tie.pixel_2_3) << "b = " << tie.b_steps << " steps";
        EXPECT_EQ(rows, lever(tie.a_steps, tie.even_steps)) << "b = " << tie.b_steps << " steps";
    }
}

}  // namespace
