// Our OBJ parser against Debian's tinyobjloader on the files both should read alike (valid, finite, in range):
// same triangle count, same total area, same bounds of the vertices in use.
#include "app/io/obj_loader.h"

#include "io_test_support.h"

#include <tiny_obj_loader.h>

#include <limits>

namespace {

namespace fs = std::filesystem;

struct Summary {
    std::size_t triangles = 0;
    double area = 0.0;
    glm::dvec3 min{std::numeric_limits<double>::infinity()}, max{-std::numeric_limits<double>::infinity()};
};

Summary tinyobj_summary(const fs::path& path) {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.string().c_str(),
                                     path.parent_path().string().c_str(), true);
    EXPECT_TRUE(ok) << err;
    Summary s;
    for (const tinyobj::shape_t& shape : shapes)
        for (std::size_t i = 0; i + 2 < shape.mesh.indices.size(); i += 3) {
            glm::dvec3 p[3];
            for (int k = 0; k < 3; ++k) {
                const auto v = static_cast<std::size_t>(shape.mesh.indices[i + static_cast<std::size_t>(k)].vertex_index);
                p[k] = {attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]};
                s.min = glm::min(s.min, p[k]);
                s.max = glm::max(s.max, p[k]);
            }
            s.area += 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
            ++s.triangles;
        }
    return s;
}

Summary our_summary(const fs::path& path) {
    const app::Model m = app::load_obj(path);
    Summary s;
    for (const app::Mesh& mesh : m.meshes) {
        s.triangles += mesh.triangles.size();
        s.area += io_test::triangle_area(mesh);
        for (const glm::uvec3& t : mesh.triangles)
            for (std::uint32_t i : {t.x, t.y, t.z}) {
                s.min = glm::min(s.min, glm::dvec3(mesh.positions[i]));
                s.max = glm::max(s.max, glm::dvec3(mesh.positions[i]));
            }
    }
    return s;
}

TEST(ObjVsTinyobj, SameTrianglesAreaAndBounds) {
    REQUIRE_SHARED_DATA();
    const char* files[] = {
        "models/obj/cube.obj", "models/obj/cornell_box.obj", "models/obj/catmark_torus_creases0.obj",
        "seed_data/cube.obj", "seed_data/plane.obj", "seed_data/monkey_head.obj", "seed_data/dino.obj",
        "models/bad/obj_crlf_tabs_comments.obj", "models/bad/obj_degenerate_collinear.obj",
        "models/bad/obj_degenerate_repeated_index.obj", "models/bad/obj_huge_coordinates.obj",
        "models/bad/obj_mixed_face_formats.obj", "models/bad/obj_mixed_formats_within_face.obj",
        "models/bad/obj_quads_and_ngons.obj", "models/bad/obj_tiny_coordinates.obj", "models/bad/obj_vt_vn_out_of_range.obj",
    };
    for (const char* file : files) {
        SCOPED_TRACE(file);
        const fs::path path = io_test::shared_dir() / file;
        const Summary theirs = tinyobj_summary(path), ours = our_summary(path);
        EXPECT_EQ(ours.triangles, theirs.triangles);
        EXPECT_NEAR(ours.area, theirs.area, 1e-9 * std::max(1.0, theirs.area));
        for (int a = 0; a < 3; ++a) {
            EXPECT_EQ(ours.min[a], theirs.min[a]);
            EXPECT_EQ(ours.max[a], theirs.max[a]);
        }
    }
}

}  // namespace
