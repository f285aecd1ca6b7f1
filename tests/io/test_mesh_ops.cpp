// Mesh operations on inputs with known answers (normals, transforms of normals, fitting), polygon triangulation,
// and the procedural meshes: closed, outward (CCW from outside), with unit normals that agree with the faces.
#include "app/io/obj_polygons.h"
#include "app/scene/mesh_bounds.h"
#include "app/scene/mesh_transform.h"
#include "app/scene/procedural_meshes.h"

#include "io_test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

namespace {

using app::Mesh;
using glm::vec3;

void expect_vec(const vec3& a, const vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

// Signed volume by the divergence theorem: positive when the closed surface's triangles face outwards.
double signed_volume(const Mesh& mesh) {
    double v = 0.0;
    for (const glm::uvec3& t : mesh.triangles)
        v += glm::dot(glm::dvec3(mesh.positions[t.x]), glm::cross(glm::dvec3(mesh.positions[t.y]), glm::dvec3(mesh.positions[t.z]))) / 6.0;
    return v;
}

// Vertices welded by exact position; every directed edge must appear once and its reverse once (closed, 2-manifold,
// consistently oriented).
void expect_closed(const Mesh& mesh) {
    std::map<std::array<float, 3>, std::uint32_t> weld;
    std::vector<std::uint32_t> id(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const vec3& p = mesh.positions[i];
        id[i] = weld.try_emplace({p.x + 0.0f, p.y + 0.0f, p.z + 0.0f}, static_cast<std::uint32_t>(weld.size())).first->second;
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const glm::uvec3& t : mesh.triangles) {
        const std::uint32_t a = id[t.x], b = id[t.y], c = id[t.z];
        ASSERT_TRUE(a != b && b != c && c != a) << mesh.name << ": degenerate triangle";
        ++directed[{a, b}];
        ++directed[{b, c}];
        ++directed[{c, a}];
    }
    for (const auto& [edge, count] : directed) {
        EXPECT_EQ(count, 1) << mesh.name << ": edge " << edge.first << "-" << edge.second << " used " << count << " times";
        const auto reverse = directed.find({edge.second, edge.first});
        EXPECT_TRUE(reverse != directed.end() && reverse->second == 1) << mesh.name << ": edge " << edge.first << "-" << edge.second
                                                                        << " has no opposite";
    }
}

// Each vertex normal leans the same way as the faces around it.
void expect_normals_agree_with_faces(const Mesh& mesh) {
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (const glm::uvec3& t : mesh.triangles) {
        const vec3 face = glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]);
        for (std::uint32_t i : {t.x, t.y, t.z}) EXPECT_GT(glm::dot(face, mesh.normals[i]), 0.0f) << mesh.name;
    }
    for (const vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

// Two triangles hinged on the y axis: one in z = 0 with doubled area 1 (normal +z), one in x = 0 with doubled area 3
// (normal +x). Area weighting leans 3:1 towards +x; the handout's unit average splits it evenly.
Mesh hinge() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 3}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

TEST(MeshOps, FillColor) {
    Mesh m = hinge();
    app::fill_color(m, {0.25f, 0.5f, 1.0f});
    ASSERT_EQ(m.colors.size(), 4u);
    expect_vec(m.colors[3], {0.25f, 0.5f, 1.0f});
}

TEST(MeshOps, AreaWeightedAndUnitAverageNormals) {
    Mesh area = hinge();
    app::compute_normals(area);
    expect_vec(area.normals[0], glm::normalize(vec3(3, 0, 1)));
    expect_vec(area.normals[2], glm::normalize(vec3(3, 0, 1)));
    expect_vec(area.normals[1], {0, 0, 1});
    expect_vec(area.normals[3], {1, 0, 0});
    Mesh unit = hinge();
    app::compute_normals(unit, app::NormalWeighting::UnitAverage);
    expect_vec(unit.normals[0], glm::normalize(vec3(1, 0, 1)));
    expect_vec(unit.normals[3], {1, 0, 0});
}

TEST(MeshOps, CubeNormalsByIndexAreFaceNormalsByPositionAreCornerNormals) {
    Mesh by_index = app::make_cube();
    const auto reference = by_index.normals;
    app::compute_normals(by_index, app::NormalWeighting::Area, app::NormalSharing::ByIndex);
    for (std::size_t i = 0; i < reference.size(); ++i) expect_vec(by_index.normals[i], reference[i]);

    // Welded corners: the three faces meet, each split in two triangles. The corner (+,+,+) is on the diagonal of
    // some faces and not of others, so with area weights it is not (1,1,1)/sqrt(3); the unit average over the
    // triangles touching it is what we check exactly, from the triangle list itself.
    Mesh welded = app::make_cube();
    app::compute_normals(welded, app::NormalWeighting::UnitAverage, app::NormalSharing::ByPosition);
    for (std::size_t i = 0; i < welded.positions.size(); ++i) {
        const vec3 p = welded.positions[i];
        glm::dvec3 expected(0.0);
        for (const glm::uvec3& t : welded.triangles)
            for (std::uint32_t c : {t.x, t.y, t.z})
                if (welded.positions[c] == p) expected += glm::dvec3(reference[t.x]);
        expect_vec(welded.normals[i], vec3(glm::normalize(expected)));
        // And it points out of the cube through that corner's octant.
        EXPECT_GT(welded.normals[i].x * p.x, 0.0f);
        EXPECT_GT(welded.normals[i].y * p.y, 0.0f);
        EXPECT_GT(welded.normals[i].z * p.z, 0.0f);
    }
}

TEST(MeshOps, DegenerateAndNonFiniteTrianglesGiveUnitFallbackNormals) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {std::numeric_limits<float>::quiet_NaN(), 0, 0}};
    m.triangles = {{0, 1, 2}, {0, 1, 3}};
    app::compute_normals(m);
    for (const vec3& n : m.normals) expect_vec(n, {0, 0, 1});
}

TEST(MeshOps, FlatShadingSplitsVertices) {
    Mesh m = app::make_uv_sphere(4, 6);
    const std::size_t triangles = m.triangles.size();
    app::make_flat_shaded(m);
    EXPECT_EQ(m.triangles.size(), triangles);
    EXPECT_EQ(m.positions.size(), 3 * triangles);
    EXPECT_EQ(m.uvs.size(), m.positions.size());
    for (const glm::uvec3& t : m.triangles) {
        const vec3 face = glm::normalize(glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]));
        for (std::uint32_t i : {t.x, t.y, t.z}) expect_vec(m.normals[i], face, 1e-4f);
    }
}

TEST(MeshOps, NormalsFollowTheInverseTransposeUnderNonUniformScale) {
    Mesh sphere = app::make_uv_sphere(12, 24);
    const auto unit_points = sphere.positions;
    app::apply_scale(sphere, vec3(2.0f, 1.0f, 1.0f));
    // The ellipsoid x^2/4 + y^2 + z^2 = 1 has its normal at (2x, y, z) along (x/2, y, z) for (x, y, z) on the sphere.
    for (std::size_t i = 0; i < unit_points.size(); ++i) {
        const vec3 p = unit_points[i];
        expect_vec(sphere.positions[i], {2 * p.x, p.y, p.z});
        expect_vec(sphere.normals[i], glm::normalize(vec3(p.x / 2, p.y, p.z)), 1e-5f);
    }
    expect_normals_agree_with_faces(sphere);
}

TEST(MeshOps, MirroringKeepsFrontFacesOutside) {
    Mesh cube = app::make_cube();
    app::apply_transform(cube, glm::scale(glm::mat4(1.0f), vec3(-1.0f, 1.0f, 1.0f)));
    EXPECT_NEAR(signed_volume(cube), 8.0, 1e-5);
    expect_normals_agree_with_faces(cube);
    expect_closed(cube);
}

TEST(MeshOps, RotationTranslationScaleAsTheHandoutUsesThem) {
    Mesh m;
    m.positions = {{1, 0, 0}};
    m.normals = {{1, 0, 0}};
    app::apply_rotation(m, {0, 1, 0}, -std::numbers::pi_v<float> / 4);
    const float h = std::sqrt(0.5f);
    expect_vec(m.positions[0], {h, 0, h});
    expect_vec(m.normals[0], {h, 0, h});
    app::apply_translation(m, {0, 0, -1.5f});
    expect_vec(m.positions[0], {h, 0, h - 1.5f});
    expect_vec(m.normals[0], {h, 0, h});  // translation leaves normals alone
    app::apply_scale(m, 2.0f);
    expect_vec(m.positions[0], {2 * h, 0, 2 * h - 3.0f});
    expect_vec(m.normals[0], {h, 0, h});
}

TEST(MeshOps, BoundsSkipNonFinitePositions) {
    Mesh m;
    m.positions = {{1, 2, 3}, {-1, 0, 5}, {std::numeric_limits<float>::infinity(), 0, 0}};
    const app::Bounds b = app::mesh_bounds(m);
    expect_vec(b.min, {-1, 0, 3});
    expect_vec(b.max, {1, 2, 5});
    EXPECT_TRUE(app::mesh_bounds(Mesh{}).empty());
    app::Model model;
    model.meshes.push_back(m);
    model.meshes.back().world_from_model = glm::translate(glm::mat4(1.0f), vec3(10, 0, 0));
    expect_vec(app::model_bounds(model).min, {9, 0, 3});
}

double farthest(const Mesh& m) {
    double d = 0.0;
    for (const vec3& p : m.positions) d = std::max(d, glm::length(glm::dvec3(p)));
    return d;
}

TEST(MeshOps, AutoFitPutsTheFarthestVertexAtDistanceOne) {
    Mesh torus = app::make_torus(3.0f, 1.0f);
    app::apply_translation(torus, {5, -7, 2});
    ASSERT_TRUE(app::auto_fit(torus));
    EXPECT_NEAR(farthest(torus), 1.0, 1e-6);
    expect_vec(app::mesh_bounds(torus).center(), {0, 0, 0}, 1e-6f);

    // The corpus' extremes: +-3e38 and 1e-40 (denormal) must fit without inf or NaN.
    Mesh huge;
    huge.positions = {{-1e30f, -1e30f, 0}, {3e38f, 3e38f, 3e38f}, {-3e38f, 3e38f, -3e38f}};
    ASSERT_TRUE(app::auto_fit(huge));
    EXPECT_NEAR(farthest(huge), 1.0, 1e-6);
    Mesh tiny;
    tiny.positions = {{0, 0, 0}, {1e-40f, 0, 0}, {0, 1e-40f, 0}};
    ASSERT_TRUE(app::auto_fit(tiny));
    EXPECT_NEAR(farthest(tiny), 1.0, 1e-5);
    for (const vec3& p : tiny.positions) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));

    Mesh point;
    point.positions = {{4, 4, 4}, {4, 4, 4}};
    ASSERT_TRUE(app::auto_fit(point));
    expect_vec(point.positions[0], {0, 0, 0});
    Mesh nothing;
    nothing.positions = {{std::numeric_limits<float>::quiet_NaN(), 0, 0}};
    EXPECT_FALSE(app::auto_fit(nothing));
}

TEST(MeshOps, AutoFitOfAModelBakesNodeTransforms) {
    app::Model model;
    model.meshes.push_back(app::make_cube());
    model.meshes.push_back(app::make_cube());
    model.meshes[1].world_from_model = glm::translate(glm::mat4(1.0f), vec3(4, 0, 0));
    model.cameras.push_back({});
    model.cameras[0].world_from_camera = glm::translate(glm::mat4(1.0f), vec3(2, 0, 10));
    ASSERT_TRUE(app::auto_fit(model));
    // World bounds were [-1, 5] x [-1, 1]^2: centre (2, 0, 0), farthest corner at sqrt(9 + 1 + 1).
    const double s = 1.0 / std::sqrt(11.0);
    double far = 0.0;
    for (const Mesh& m : model.meshes) {
        EXPECT_EQ(m.world_from_model, glm::mat4(1.0f));
        far = std::max(far, farthest(m));
    }
    EXPECT_NEAR(far, 1.0, 1e-6);
    expect_vec(vec3(model.cameras[0].world_from_camera[3]), vec3(0, 0, static_cast<float>(10 * s)));
    EXPECT_NEAR(model.cameras[0].znear, 0.1 * s, 1e-6);
}

TEST(MeshOps, FlattenBakesTransformsAndKeepsMaterialColours) {
    app::Model model;
    model.materials.resize(2);
    model.materials[0].base_color = {1, 0, 0};
    model.materials[1].base_color = {0, 1, 0};
    model.meshes.push_back(app::make_cube());
    model.meshes.push_back(app::make_plane());
    model.meshes[0].material = 0;
    model.meshes[1].material = 1;
    model.meshes[1].world_from_model = glm::translate(glm::mat4(1.0f), vec3(0, -3, 0));
    const Mesh flat = app::flatten(model);
    EXPECT_EQ(flat.positions.size(), 24u + 4u);
    EXPECT_EQ(flat.triangles.size(), 12u + 2u);
    EXPECT_EQ(flat.material, -1);
    ASSERT_EQ(flat.colors.size(), flat.positions.size());
    expect_vec(flat.colors.front(), {1, 0, 0});
    expect_vec(flat.colors.back(), {0, 1, 0});
    expect_vec(flat.positions.back(), model.meshes[1].positions.back() + vec3(0, -3, 0));
    EXPECT_EQ(flat.triangles.back(), model.meshes[1].triangles.back() + 24u);
    EXPECT_EQ(flat.normals.size(), flat.positions.size());
}

// [SECTION] Triangulation

double polygon_area(const std::vector<vec3>& poly) {  // in z = 0, counter-clockwise positive
    double a = 0.0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const vec3 &p = poly[i], &q = poly[(i + 1) % poly.size()];
        a += 0.5 * (static_cast<double>(p.x) * static_cast<double>(q.y) - static_cast<double>(q.x) * static_cast<double>(p.y));
    }
    return a;
}

void expect_triangulates(const std::vector<vec3>& poly) {
    const auto triangles = app::triangulate_polygon(poly);
    ASSERT_EQ(triangles.size(), poly.size() - 2);
    double area = 0.0;
    for (const glm::uvec3& t : triangles) {
        const double signed_area = 0.5 * glm::cross(glm::dvec3(poly[t.y] - poly[t.x]), glm::dvec3(poly[t.z] - poly[t.x])).z;
        EXPECT_GT(signed_area * polygon_area(poly), 0.0) << "triangle " << t.x << " " << t.y << " " << t.z << " flips the winding";
        area += signed_area;
    }
    EXPECT_NEAR(area, polygon_area(poly), 1e-9);
}

TEST(Triangulate, ConvexAndConcavePolygonsKeepAreaAndWinding) {
    expect_triangulates({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    expect_triangulates({{4, 0, 0}, {6, 0, 0}, {6, 1, 0}, {5, 1, 0}, {5, 2, 0}, {4, 2, 0}});        // L
    expect_triangulates({{9, 1, 0}, {8, 1, 0}, {8, 2, 0}, {7, 2, 0}, {7, 0, 0}, {9, 0, 0}});        // L from a reflex corner
    expect_triangulates({{0, 0, 0}, {5, 0, 0}, {5, 3, 0}, {4, 3, 0}, {4, 1, 0}, {3, 1, 0}, {3, 3, 0}, {2, 3, 0},
                         {2, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}});                               // comb
    expect_triangulates({{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}});                              // clockwise
    expect_triangulates({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}});                   // collinear corner
}

TEST(Triangulate, NonPlanarAndDegenerateInputStillGivesNMinusTwo) {
    // A concave L tilted out of every axis plane.
    std::vector<vec3> tilted = {{4, 0, 0}, {6, 0, 0}, {6, 1, 0}, {5, 1, 0}, {5, 2, 0}, {4, 2, 0}};
    const glm::mat4 tilt = glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(vec3(1, 2, 3)));
    for (vec3& p : tilted) p = vec3(tilt * glm::vec4(p, 1.0f));
    const auto t = app::triangulate_polygon(tilted);
    ASSERT_EQ(t.size(), 4u);
    double area = 0.0;
    for (const glm::uvec3& tri : t) area += 0.5 * glm::length(glm::cross(glm::dvec3(tilted[tri.y] - tilted[tri.x]), glm::dvec3(tilted[tri.z] - tilted[tri.x])));
    EXPECT_NEAR(area, 3.0, 1e-5);
    EXPECT_EQ(app::triangulate_polygon(std::vector<vec3>{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}).size(), 2u);
    EXPECT_EQ(app::triangulate_polygon(std::vector<vec3>{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}}).size(), 3u);
    EXPECT_TRUE(app::triangulate_polygon(std::vector<vec3>{{0, 0, 0}, {1, 0, 0}}).empty());
}

// [SECTION] Procedural meshes

TEST(Procedural, SphereIsClosedOutwardAndUnit) {
    const Mesh s = app::make_uv_sphere(16, 32, 2.0f);
    EXPECT_EQ(s.triangles.size(), 2u * 32 * (16 - 1));
    expect_closed(s);
    expect_normals_agree_with_faces(s);
    const double exact = 4.0 / 3.0 * std::numbers::pi * 8.0;
    EXPECT_GT(signed_volume(s), 0.95 * exact);
    EXPECT_LT(signed_volume(s), exact);
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
        EXPECT_NEAR(glm::length(s.positions[i]), 2.0f, 1e-5f);
        expect_vec(s.normals[i], s.positions[i] / 2.0f);
        EXPECT_TRUE(s.uvs[i].x >= 0.0f && s.uvs[i].x <= 1.0f && s.uvs[i].y >= 0.0f && s.uvs[i].y <= 1.0f);
    }
    expect_closed(app::make_uv_sphere(2, 3));  // the smallest: two pole fans
}

TEST(Procedural, CubeIsClosedOutwardWithOneNormalPerFace) {
    const Mesh c = app::make_cube(3.0f);
    EXPECT_EQ(c.positions.size(), 24u);
    EXPECT_EQ(c.triangles.size(), 12u);
    expect_closed(c);
    expect_normals_agree_with_faces(c);
    EXPECT_NEAR(signed_volume(c), 27.0, 1e-4);
    const app::Bounds b = app::mesh_bounds(c);
    expect_vec(b.min, vec3(-1.5f));
    expect_vec(b.max, vec3(1.5f));
}

TEST(Procedural, TorusIsClosedOutward) {
    const Mesh t = app::make_torus(1.0f, 0.25f, 24, 12);
    EXPECT_EQ(t.triangles.size(), 2u * 24 * 12);
    expect_closed(t);
    expect_normals_agree_with_faces(t);
    // Inscribed polygons: 12 sides keep 95.5% of the tube's section, 24 segments 98.9% of the ring.
    const double exact = 2.0 * std::numbers::pi * std::numbers::pi * 1.0 * 0.25 * 0.25;
    EXPECT_GT(signed_volume(t), 0.93 * exact);
    EXPECT_LT(signed_volume(t), exact);
}

TEST(Procedural, PlaneFacesUpWithUvsOverTheSquare) {
    const Mesh p = app::make_plane(4.0f, 3);
    EXPECT_EQ(p.positions.size(), 16u);
    EXPECT_EQ(p.triangles.size(), 18u);
    for (const glm::uvec3& t : p.triangles) {
        const vec3 n = glm::cross(p.positions[t.y] - p.positions[t.x], p.positions[t.z] - p.positions[t.x]);
        EXPECT_GT(n.y, 0.0f);
    }
    EXPECT_NEAR(io_test::triangle_area(p), 16.0, 1e-5);
    // uv (0, 0) at (-2, 0, 2), u along +x, v along -z.
    expect_vec(p.positions.front(), {-2, 0, 2});
    EXPECT_EQ(p.uvs.front(), glm::vec2(0, 0));
    expect_vec(p.positions.back(), {2, 0, -2});
    EXPECT_EQ(p.uvs.back(), glm::vec2(1, 1));
}

}  // namespace
