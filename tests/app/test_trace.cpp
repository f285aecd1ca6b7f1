// --trace and --trace-pixel (app/render/trace.h, app/render/trace_3d.h) and the handout's operator<< (app/render/handout_print.h): the
// printed numbers checked against the handout's formulas, computed here from the formulas alone.
#include "app/io/image_io.h"
#include "app/io/scene_json.h"
#include "app/render/handout_print.h"
#include "app/render/renderer.h"
#include "app/render/trace.h"
#include "app/render/trace_3d.h"
#include "raster/bresenham.h"
#include "tests/raster/reference_raster.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

app::Scene load(const std::string& name) { return app::load_scene(fs::path(RENDU_ASSET_SCENE_DIR) / (name + ".json")); }

std::string trace_of(const app::Scene& scene) {
    std::ostringstream out;
    app::print_trace(scene, out);
    app::print_trace_3d(scene, out);
    return out.str();
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// The numbers of "label (a, b, c)" or "label (a, b, c, d)" on a line.
std::vector<float> numbers_after(const std::string& line, const std::string& label) {
    const std::size_t at = line.find(label);
    EXPECT_NE(at, std::string::npos) << "'" << label << "' not in '" << line << "'";
    if (at == std::string::npos) return {};
    std::vector<float> values;
    const std::size_t open = line.find('(', at + label.size());
    const std::size_t close = line.find(')', open);
    std::istringstream in(line.substr(open + 1, close - open - 1));
    for (std::string item; std::getline(in, item, ',');) values.push_back(std::stof(item));
    return values;
}

float number_after(const std::string& line, const std::string& label) {
    const std::size_t at = line.find(label);
    EXPECT_NE(at, std::string::npos) << "'" << label << "' not in '" << line << "'";
    if (at == std::string::npos) return NAN;
    return std::stof(line.substr(at + label.size()));
}

void expect_near(const std::vector<float>& printed, const std::vector<double>& formula, const std::string& what) {
    ASSERT_EQ(printed.size(), formula.size()) << what;
    for (std::size_t i = 0; i < printed.size(); ++i)
        EXPECT_NEAR(printed[i], formula[i], 2e-5 + 1e-5 * std::abs(formula[i])) << what << " [" << i << "]";
}

// ---- 2D ----

TEST(Trace2D, HandoutLineListsItsPixelsWeightsAndColour) {
    const std::vector<std::string> lines = lines_of(trace_of(load("line_handout")));
    ASSERT_EQ(lines.size(), 9u);
    EXPECT_EQ(lines[0], "draw[0] line (5,5) -> (12,9): octant 0, 8 pixels");
    const std::vector<glm::ivec2> pixels = reference::line({5, 5}, {12, 9});
    for (std::size_t k = 0; k < pixels.size(); ++k) {
        std::ostringstream expected;
        expected << "  " << k << " (" << pixels[k].x << ',' << pixels[k].y << ") alpha=" << reference::alpha({5, 5}, {12, 9}, pixels[k])
                 << " c=(0,0,0)";
        EXPECT_EQ(lines[k + 1], expected.str());
    }
    EXPECT_EQ(lines.back(), "  7 (12,9) alpha=1 c=(0,0,0)");
}

TEST(Trace2D, OnePixelLineHasAlphaZero) {
    EXPECT_EQ(trace_of(load("line_one_pixel")), "draw[0] line (5,5) -> (5,5): octant 0, 1 pixels\n  0 (5,5) alpha=0 c=(1,0,0)\n");
}

TEST(Trace2D, DepthLinesPrintEachPixelsColourAndDepth) {
    const app::Scene scene = load("depth_lines_points");
    const std::vector<std::string> lines = lines_of(trace_of(scene));
    const auto& red = std::get<app::LineDraw>(scene.draws[0]);
    const std::vector<glm::ivec2> pixels = reference::line(red.p0, red.p1);
    ASSERT_GT(lines.size(), pixels.size());
    EXPECT_EQ(lines[0], "draw[0] line (2,20) -> (37,20): octant 0, 36 pixels");
    for (std::size_t k = 0; k < pixels.size(); ++k) {
        const float a = reference::alpha(pixels.front(), pixels.back(), pixels[k]);
        const glm::vec4 v = reference::blend(glm::vec4(red.c0, (*red.z)[0]), glm::vec4(red.c1, (*red.z)[1]), a);
        std::ostringstream expected;
        expected << "  " << k << " (" << pixels[k].x << ',' << pixels[k].y << ") alpha=" << a << " c=(" << v.r << ',' << v.g << ',' << v.b
                 << ") z=" << v.w;
        EXPECT_EQ(lines[k + 1], expected.str());
    }
    EXPECT_EQ(lines.back(), "draw[5] point (30,30) (0.6,0.2,0.8) z=0");
}

// Question 20: the table of the values 0, 1, 2 as plain numbers, and exactly 0, 1 and 2 at the vertices.
TEST(Trace2D, ScalarValuesGiveTheHandoutsScanlineTable) {
    const std::string text = trace_of(load("scanline_values"));
    const auto rows = reference::scanline<float>({15, 12}, {2, 17}, {6, 3}, 0.0f, 1.0f, 2.0f);
    std::ostringstream expected;
    expected << "triangle (15,12) (2,17) (6,3): scanline, " << rows.size() << " rows\n";
    for (const auto& [y, ends] : rows)
        expected << "  y=" << y << "  left (" << ends.left.x << ',' << ends.left.y << ") " << ends.left_value << "  right (" << ends.right.x
                 << ',' << ends.right.y << ") " << ends.right_value << '\n';
    const std::size_t table = text.find("triangle (15,12)");
    ASSERT_NE(table, std::string::npos) << text;
    EXPECT_EQ(text.substr(table), expected.str());
    EXPECT_NE(text.find("  y=12  left"), std::string::npos);
    EXPECT_NE(text.find("right (15,12) 0\n"), std::string::npos);
    EXPECT_NE(text.find("  y=17  left (2,17) 1  right"), std::string::npos);
    EXPECT_NE(text.find("  y=3  left (6,3) 2  right (6,3) 2\n"), std::string::npos);
}

TEST(HandoutPrint, LineAndWeightsAndTablePrintAsTheHandoutShows) {
    raster::LineDiscrete line;
    line.push_back({4, 5});
    line.push_back({5, 6});
    line.push_back({6, 7});
    std::ostringstream out;
    out << line;
    EXPECT_EQ(out.str(), "(4,5) (5,6) (6,7)");
    out.str("");
    raster::LineDiscrete handout;
    raster::bresenham({5, 5}, {12, 9}, handout);
    out << handout << '\n' << raster::LineInterpolationParameter(handout);
    EXPECT_EQ(out.str().substr(0, out.str().find('\n')), "(5,5) (6,6) (7,6) (8,7) (9,7) (10,8) (11,8) (12,9)");
    EXPECT_EQ(out.str().substr(out.str().find('\n') + 1).substr(0, 2), "0 ");
    EXPECT_EQ(out.str().substr(out.str().size() - 2), " 1");
    out.str("");
    out << raster::triangle_scanline_factory({0, 0}, {2, 0}, {0, 1}, 0.0f, 1.0f, 2.0f);
    // (1,1) lies on the edge (2,0) -> (0,1), at the straight-distance weight |(1,1) - (2,0)| / |(0,1) - (2,0)|.
    std::ostringstream expected;
    expected << "  y=0  left (0,0) 0  right (2,0) 1\n  y=1  left (0,1) 2  right (1,1) "
             << reference::blend(1.0f, 2.0f, reference::alpha({2, 0}, {0, 1}, {1, 1})) << '\n';
    EXPECT_EQ(out.str(), expected.str());
}

// ---- 3D ----

// The handout's matrices (§6.3): gluPerspective written out, model and view identity.
glm::dmat4 handout_perspective(double fovy_deg, double aspect, double near, double far) {
    const double f = 1.0 / std::tan(glm::radians(fovy_deg) / 2.0);
    glm::dmat4 p(0.0);
    p[0][0] = f / aspect;
    p[1][1] = f;
    p[2][2] = (far + near) / (near - far);
    p[3][2] = 2.0 * far * near / (near - far);
    p[2][3] = -1.0;
    return p;
}

struct HandoutVertex {
    glm::dvec3 model;
    glm::dvec3 normal;
};

// handout_6_lit_triangle_per_vertex.json, read as its author wrote it.
const std::array<HandoutVertex, 3> kLitTriangle{{{{-0.8, -0.6, -2.0}, {0.357771, 0.268328, 0.894427}},
                                                 {{0.8, -0.6, -2.0}, {0.498273, -0.249136, 0.830455}},
                                                 {{0.0, 0.8, -2.0}, {0.0, 0.573462, 0.819232}}}};
const glm::dvec3 kLitTriangleColour{1.0, 0.6, 0.2};

TEST(Trace3D, VerticesGoThroughModelViewClipNdcToPixelAndDepthAsTheFormulasSay) {
    const app::Scene scene = load("handout_6_lit_triangle_per_vertex");
    const std::vector<std::string> lines = lines_of(trace_of(scene));
    const glm::dmat4 projection = handout_perspective(60.0, 1.0, 0.1, 20.0);
    const double width = 120.0, height = 120.0;
    std::size_t at = 0;
    for (int i = 0; i < 3; ++i) {
        while (at < lines.size() && lines[at] != "  vertex " + std::to_string(i)) ++at;
        ASSERT_LT(at + 5, lines.size()) << "vertex " << i << " not traced";
        const HandoutVertex& v = kLitTriangle[static_cast<std::size_t>(i)];
        const glm::dvec4 clip = projection * glm::dvec4(v.model, 1.0);  // model and view identity
        const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
        const double wx = (ndc.x + 1.0) / 2.0 * width, wy = (1.0 - ndc.y) / 2.0 * height;
        expect_near(numbers_after(lines[at + 1], "model"), {v.model.x, v.model.y, v.model.z}, "model");
        expect_near(numbers_after(lines[at + 2], "view"), {v.model.x, v.model.y, v.model.z}, "view");
        expect_near(numbers_after(lines[at + 3], "clip"), {clip.x, clip.y, clip.z, clip.w}, "clip");
        expect_near(numbers_after(lines[at + 4], "ndc"), {ndc.x, ndc.y, ndc.z}, "ndc");
        expect_near(numbers_after(lines[at + 5], "window"), {wx, wy}, "window");
        expect_near(numbers_after(lines[at + 5], "pixel"), {std::floor(wx), std::floor(wy)}, "pixel");
        EXPECT_NEAR(number_after(lines[at + 5], "depth "), (ndc.z + 1.0) / 2.0, 1e-6);
        EXPECT_GT(ndc.z, -1.0);
        EXPECT_LT(ndc.z, 1.0);
    }
    bool front = false;
    for (const std::string& line : lines) front = front || line == "  triangle[0] vertices 0 1 2: front-facing";
    EXPECT_TRUE(front);
}

TEST(Trace3D, GouraudVerticesCarryTheHandoutsPhongTerms) {
    const app::Scene scene = load("handout_6_lit_triangle_per_vertex");
    ASSERT_EQ(scene.settings.shading, app::Shading::Gouraud);
    const std::vector<std::string> lines = lines_of(trace_of(scene));
    const double ka = 0.2, kd = 0.8, ks = 0.6, es = 128.0;
    int checked = 0;
    for (std::size_t at = 0; at < lines.size(); ++at) {
        if (lines[at].rfind("  vertex ", 0) != 0) continue;
        const int i = std::stoi(lines[at].substr(9));
        ASSERT_LT(at + 10, lines.size());
        ASSERT_EQ(lines[at + 6].rfind("    lighting at the vertex", 0), 0u) << lines[at + 6];
        const HandoutVertex& v = kLitTriangle[static_cast<std::size_t>(i)];
        // The light is at the eye, the origin of view space; the camera too.
        const glm::dvec3 p = v.model, n = glm::normalize(v.normal);
        const glm::dvec3 u_l = glm::normalize(-p), t = glm::normalize(-p);
        const glm::dvec3 s = 2.0 * glm::dot(n, u_l) * n - u_l;
        const double n_l = std::clamp(glm::dot(n, u_l), 0.0, 1.0), s_t = std::clamp(glm::dot(s, t), 0.0, 1.0);
        const double ia = ka, id = kd * n_l, is = ks * std::pow(s_t, es);
        const glm::dvec3 colour = (ia + id) * kLitTriangleColour + is * glm::dvec3(1.0);
        const std::string& vectors = lines[at + 7];
        expect_near(numbers_after(vectors, "n "), {n.x, n.y, n.z}, "n");
        expect_near(numbers_after(vectors, "uL "), {u_l.x, u_l.y, u_l.z}, "uL");
        expect_near(numbers_after(vectors, "t "), {t.x, t.y, t.z}, "t");
        expect_near(numbers_after(vectors, "s "), {s.x, s.y, s.z}, "s");
        EXPECT_NEAR(number_after(lines[at + 8], "<n,uL> "), n_l, 2e-5);
        EXPECT_NEAR(number_after(lines[at + 8], "<s,t> "), s_t, 2e-5);
        EXPECT_NEAR(number_after(lines[at + 9], "ambient "), ia, 1e-6);
        EXPECT_NEAR(number_after(lines[at + 9], "diffuse "), id, 2e-5);
        EXPECT_NEAR(number_after(lines[at + 9], "specular "), is, 2e-5 + 1e-4 * is);
        expect_near(numbers_after(lines[at + 10], "albedo "), {1.0, 0.6, 0.2}, "albedo");
        expect_near(numbers_after(lines[at + 10], "colour "), {colour.r, colour.g, colour.b}, "colour");
        ++checked;
    }
    EXPECT_EQ(checked, 3);
}

// The fragment trace gives the colour that the frame holds at that pixel, to the 8-bit level, for each lit shading.
TEST(Trace3D, FragmentColourIsTheRenderedPixel) {
    for (const app::Shading shading : {app::Shading::Gouraud, app::Shading::Phong, app::Shading::Blinn, app::Shading::Flat}) {
        app::Scene scene = load("handout_6_lit_triangle_per_vertex");
        scene.settings.shading = shading;
        raster::Framebuffer frame;
        app::render_frame(scene, scene.camera, scene.settings, frame);
        const app::Rgb8Image image = app::to_rgb8(frame.color);
        int traced = 0;
        for (const glm::ivec2 pixel : {glm::ivec2{60, 60}, glm::ivec2{40, 80}, glm::ivec2{75, 72}, glm::ivec2{60, 35}}) {
            const auto fragment = app::trace_fragment(scene, scene.camera, scene.settings, {scene.width, scene.height}, pixel);
            ASSERT_TRUE(fragment.has_value()) << pixel.x << "," << pixel.y;
            EXPECT_EQ(fragment->lighting.has_value(), shading == app::Shading::Phong || shading == app::Shading::Blinn);
            const std::size_t i = static_cast<std::size_t>(3 * (pixel.x + image.width * pixel.y));
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(raster::to_byte(fragment->color[c]), image.rgb[i + static_cast<std::size_t>(c)], 1)
                    << "shading " << static_cast<int>(shading) << " pixel " << pixel.x << "," << pixel.y << " channel " << c;
            ++traced;
        }
        EXPECT_EQ(traced, 4);
        EXPECT_FALSE(app::trace_fragment(scene, scene.camera, scene.settings, {scene.width, scene.height}, {2, 2}).has_value())
            << "a corner of the frame outside the triangle";
    }
}

// The viewer's window for the triangle under the cursor prints the very lines --trace prints for its vertices.
TEST(Trace3D, TriangleTextIsTheTracesVertexBlocks) {
    const app::Scene scene = load("handout_6_lit_triangle_per_vertex");
    const std::string trace = trace_of(scene);
    std::ostringstream out;
    app::print_triangle(out, app::trace_triangle(scene, scene.camera, scene.settings, {scene.width, scene.height}, 0, 0), scene.settings.shading);
    const std::vector<std::string> lines = lines_of(out.str());
    ASSERT_EQ(lines.size(), 1u + 3u * 11u);
    EXPECT_EQ(lines[0], "mesh[0] triangle[0], shading gouraud: front-facing");
    const std::string vertices = out.str().substr(out.str().find('\n') + 1);
    EXPECT_NE(trace.find(vertices), std::string::npos) << "not in --trace:\n" << vertices;
}

TEST(Trace3D, BigMeshesPrintOneLine) {
    const std::string text = trace_of(load("handout_6_sphere_sum"));
    EXPECT_EQ(lines_of(text).size(), 1u) << text;
    EXPECT_NE(text.find("at most 16 triangles"), std::string::npos) << text;
}

}  // namespace
