// The OBJ loader: every face syntax, polygons, materials and textures on small inline files; the bad/ corpus
// (each file fails with a one-line message naming it and the line, or loads what is valid); the real models and
// the handout's seed data, cross-checked against Debian's tinyobjloader where both should agree.
#include "app/io/obj_loader.h"
#include "app/scene/error.h"
#include "app/scene/mesh_bounds.h"
#include "app/scene/mesh_transform.h"

#include "io_test_support.h"

#include <algorithm>
#include <cmath>

namespace {

using app::InputError;
using app::Model;
namespace fs = std::filesystem;

Model parse(const std::string& text, const app::LoadOptions& options = {}) { return app::parse_obj(text, "test.obj", ".", options); }

// The message of the InputError that parsing `text` throws ("" when it does not throw).
std::string parse_error(const std::string& text) {
    try {
        parse(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

bool has_warning(const Model& m, const std::string& part) {
    return std::any_of(m.warnings.begin(), m.warnings.end(), [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

const std::string kSquare = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

TEST(ObjParse, EveryFaceVertexForm) {
    const Model m = parse(kSquare + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                                    "f 1/1/1 2/2/1 3/3/1\n"
                                    "f 1/1/1 3/3/1 4/4/1\n");
    ASSERT_EQ(m.meshes.size(), 1u);
    const app::Mesh& mesh = m.meshes[0];
    EXPECT_EQ(mesh.triangles.size(), 2u);
    EXPECT_EQ(mesh.positions.size(), 4u);  // corners (v, vt, vn) shared between the two faces
    ASSERT_EQ(mesh.uvs.size(), 4u);
    ASSERT_EQ(mesh.normals.size(), 4u);
    EXPECT_TRUE(mesh.colors.empty());
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(mesh.uvs[i], glm::vec2(mesh.positions[i]));
    EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));

    const Model v_only = parse(kSquare + "f 1 2 3 4\n");
    EXPECT_TRUE(v_only.meshes[0].uvs.empty());
    EXPECT_TRUE(v_only.meshes[0].normals.empty());  // no fake normals: computing them is the caller's job
    const Model v_vt = parse(kSquare + "vt 0 0\nvt 1 1\nf 1/1 2/2 3/2\n");
    EXPECT_EQ(v_vt.meshes[0].uvs.size(), 3u);
    EXPECT_TRUE(v_vt.meshes[0].normals.empty());
    const Model v_vn = parse(kSquare + "vn 0 0 2\nf 1//1 2//1 3//1\n");
    EXPECT_TRUE(v_vn.meshes[0].uvs.empty());
    EXPECT_EQ(v_vn.meshes[0].normals[2], glm::vec3(0, 0, 1));  // normalised on load
}

TEST(ObjParse, NegativeIndicesCountBackFromTheLastDefinition) {
    const Model m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -3 -2\n");
    ASSERT_EQ(m.meshes[0].triangles.size(), 2u);
    EXPECT_EQ(m.meshes[0].positions.size(), 3u);  // both faces name the same three vertices
    EXPECT_EQ(parse_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 -2 -1\n"), "test.obj:4: face index -4 out of range -3..-1");
}

TEST(ObjParse, ErrorsNameTheFileAndLine) {
    EXPECT_EQ(parse_error(kSquare + "\n# comment\nf 1 2 9\n"), "test.obj:7: face index 9 out of range 1..4");
    EXPECT_EQ(parse_error(kSquare + "f 0 1 2\n"), "test.obj:5: face index 0 out of range 1..4");
    EXPECT_EQ(parse_error("f 1 2 3\nv 0 0 0\n"), "test.obj:1: face index 1 out of range: no 'v' defined before this line");
    EXPECT_EQ(parse_error("v 1 x 0\n"), "test.obj:1: bad number 'x' in 'v' statement");
    EXPECT_EQ(parse_error("v 1\n"), "test.obj:1: 'v' needs x y z (optionally w, or r g b), got 1 values");
    EXPECT_EQ(parse_error(kSquare + "f 1/ 2/ 3/\n"), "test.obj:5: bad vertex '1/' (expected v, v/vt, v//vn or v/vt/vn)");
    EXPECT_EQ(parse_error(kSquare + "f 1//// 2 3\n"), "test.obj:5: bad vertex '1////': more than v/vt/vn");
    EXPECT_EQ(parse_error(kSquare + "f 1 2\n"), "test.obj:5: face with 2 vertices (needs at least 3)");
    EXPECT_EQ(parse_error(kSquare + "f 1 2 3x\n"), "test.obj:5: bad index '3x' in '3x'");
    EXPECT_EQ(parse_error(""), "test.obj: no geometry (no faces, lines or points)");
    EXPECT_EQ(parse_error("# only a comment\nv 1 2 3\n"), "test.obj: no geometry (no faces, lines or points)");
    EXPECT_EQ(parse_error(std::string("v 0 0 0\nv 1\0 0 0\n", 18)), "test.obj:2: binary data (a NUL byte): not an OBJ text file");
}

TEST(ObjParse, CrlfTabsCommentsAndContinuationLines) {
    const Model m = parse("# header\r\nv\t0 0 0\r\nv 1\t0    0 # trailing\r\n   v 0 1 0\r\n\r\nf 1 \\\r\n 2 3\r\n");
    ASSERT_EQ(m.meshes.size(), 1u);
    EXPECT_EQ(m.meshes[0].triangles.size(), 1u);
    EXPECT_EQ(m.meshes[0].positions[1], glm::vec3(1, 0, 0));
    // A continued line still reports the line it started on.
    EXPECT_EQ(parse_error("v 0 0 0\nf 1 \\\n 2 3\n"), "test.obj:2: face index 2 out of range 1..1");
}

TEST(ObjParse, ConcavePolygonsAreEarClipped) {
    // The L-shaped hexagon listed from its reflex corner: a fan from vertex 1 would leave the polygon.
    const Model m = parse("v 9 1 0\nv 8 1 0\nv 8 2 0\nv 7 2 0\nv 7 0 0\nv 9 0 0\nf 1 2 3 4 5 6\n");
    ASSERT_EQ(m.meshes[0].triangles.size(), 4u);
    EXPECT_NEAR(io_test::triangle_area(m), 3.0, 1e-9);
    for (const glm::uvec3& t : m.meshes[0].triangles) {
        const auto& p = m.meshes[0].positions;
        EXPECT_GT(glm::cross(p[t.y] - p[t.x], p[t.z] - p[t.x]).z, 0.0f);  // the file's counter-clockwise winding
    }
}

TEST(ObjParse, ObjectsGroupsAndMaterialsSplitMeshes) {
    const Model m = parse(kSquare + "o box\ng front\nf 1 2 3\ng back\nf 1 3 4\ng front\nf 4 3 2\nusemtl red\nf 1 2 4\n");
    ASSERT_EQ(m.meshes.size(), 3u);
    EXPECT_EQ(m.meshes[0].name, "box/front");
    EXPECT_EQ(m.meshes[0].triangles.size(), 2u);  // the group came back: same mesh
    EXPECT_EQ(m.meshes[1].name, "box/back");
    EXPECT_EQ(m.meshes[2].material, 0);
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_EQ(m.materials[0].name, "red");
    EXPECT_TRUE(has_warning(m, "material 'red' is not defined"));
}

TEST(ObjParse, VertexColoursLinesAndPoints) {
    const Model m = parse("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\nl 1 2 3\np 1 3\n");
    const app::Mesh& mesh = m.meshes[0];
    ASSERT_EQ(mesh.colors.size(), 3u);
    EXPECT_EQ(mesh.colors[1], glm::vec3(0, 1, 0));
    EXPECT_EQ(mesh.lines.size(), 2u);
    EXPECT_EQ(mesh.points.size(), 2u);
    // One uncoloured vertex in use drops the colour stream.
    EXPECT_TRUE(parse("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0 0 1\nf 1 2 3\n").meshes[0].colors.empty());
}

TEST(ObjParse, NonFiniteVerticesDropTheirFacesWithAWarning) {
    const Model m = parse("v nan 0 0\nv 1 inf 0\nv 0 1 0\nv 0 0 0\nv 1 0 0\nf 1 2 3\nf 3 4 5\n");
    EXPECT_EQ(io_test::triangle_count(m), 1u);
    EXPECT_TRUE(has_warning(m, "test.obj:1: 2 vertices with NaN or infinite coordinates; 1 faces, lines or points using them dropped"));
    EXPECT_EQ(parse_error("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
              "test.obj: no geometry left: every face uses a vertex with NaN or infinite coordinates (first at line 4)");
}

TEST(ObjParse, OutOfRangeTexcoordAndNormalIndicesAreWarnings) {
    const Model m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/5/1 2/1/9 3/1/1\n");
    ASSERT_EQ(io_test::triangle_count(m), 1u);
    EXPECT_TRUE(has_warning(m, "test.obj:6: vt index 5 out of range 1..1; corner has no uv"));
    EXPECT_TRUE(has_warning(m, "test.obj:6: vn index 9 out of range 1..1; corner has no normal"));
    EXPECT_TRUE(m.meshes[0].normals.empty());      // one corner without: the mesh's normals go
    EXPECT_EQ(m.meshes[0].uvs.size(), 3u);         // the uv-less corner reads (0, 0)
    EXPECT_EQ(m.meshes[0].uvs[0], glm::vec2(0, 0));
}

TEST(ObjParse, WarningsOfOneKindAreCapped) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < 20; ++i) text += "f 1//1 2//1 3//1\n";
    app::LoadOptions options;
    options.max_warnings_per_kind = 3;
    const Model m = parse(text, options);
    const auto n = std::count_if(m.warnings.begin(), m.warnings.end(), [](const std::string& w) { return w.find("vn index") != std::string::npos; });
    EXPECT_EQ(n, 3);
    EXPECT_TRUE(has_warning(m, "... and 57 more like it"));
}

TEST(ObjParse, LoadOptionsDropStreams) {
    app::LoadOptions options;
    options.normals = options.uvs = false;
    const Model m = parse(kSquare + "vt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n", options);
    EXPECT_TRUE(m.meshes[0].uvs.empty());
    EXPECT_TRUE(m.meshes[0].normals.empty());
}

TEST(ObjFiles, MaterialLibraryAndTextureResolveBesideTheirFiles) {
    const io_test::TempDir dir("mtl");
    fs::create_directories(dir.path() / "materials" / "maps");
    // A 2 x 1 P3 texture: red then blue.
    io_test::write_file(dir.path() / "materials" / "maps" / "stripe.ppm", "P3\n2 1\n255\n255 0 0  0 0 255\n");
    io_test::write_file(dir.path() / "materials" / "scene.mtl",
                        "newmtl painted\nKd 0.5 0.25 1\nmap_Kd -s 2 2 1 -o 0.5 0 maps\\stripe.ppm\n"
                        "newmtl plain\nKd 1 0 0\nmap_Kd missing.png\n");
    io_test::write_file(dir.path() / "model.obj", "mtllib materials/scene.mtl\n" + kSquare +
                                                      "vt 0 0\nusemtl painted\nf 1/1 2/1 3/1\nusemtl plain\nf 1 3 4\n");
    const Model m = app::load_obj(dir.path() / "model.obj");
    ASSERT_EQ(m.materials.size(), 2u);
    const app::Material& painted = m.materials[0];
    EXPECT_EQ(painted.base_color, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_EQ(painted.uv_scale, glm::vec2(2, 2));
    EXPECT_EQ(painted.uv_offset, glm::vec2(0.5f, 0));
    ASSERT_EQ(painted.base_color_texture, 0);
    const app::TextureImage& stripe = m.textures[0];
    ASSERT_EQ(stripe.texels.width(), 2);
    EXPECT_EQ(stripe.texels(0, 0), (raster::Rgba8{255, 0, 0, 255}));
    EXPECT_EQ(stripe.texels(1, 0), (raster::Rgba8{0, 0, 255, 255}));
    // The missing map becomes the magenta checker, loudly.
    ASSERT_EQ(m.materials[1].base_color_texture, 1);
    EXPECT_EQ(m.textures[1].texels(0, 0), (raster::Rgba8{255, 0, 255, 255}));
    EXPECT_TRUE(has_warning(m, "texture not loaded"));
    EXPECT_EQ(m.meshes.size(), 2u);
    io_test::expect_well_formed(m);
}

TEST(ObjFiles, MissingMaterialLibraryIsAWarningAndBadMtlAnError) {
    const io_test::TempDir dir("mtl-bad");
    io_test::write_file(dir.path() / "a.obj", "mtllib nowhere.mtl\n" + kSquare + "usemtl x\nf 1 2 3\n");
    const Model m = app::load_obj(dir.path() / "a.obj");
    EXPECT_TRUE(has_warning(m, "material library 'nowhere.mtl' not found"));
    io_test::write_file(dir.path() / "bad.mtl", "newmtl x\nKd 1 oops 0\n");
    io_test::write_file(dir.path() / "b.obj", "mtllib bad.mtl\n" + kSquare + "f 1 2 3\n");
    try {
        app::load_obj(dir.path() / "b.obj");
        ADD_FAILURE() << "bad.mtl loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), (dir.path() / "bad.mtl").string() + ":2: bad number 'oops' in 'Kd'");
    }
    EXPECT_THROW(app::load_obj(dir.path() / "does_not_exist.obj"), InputError);
    EXPECT_THROW(app::load_obj(dir.path()), InputError);
}

// The rule for the files a model names (app/io/model_files.h), as in glTF: relative to the naming file's folder, ..
// allowed; an absolute path or a URI refused with a line naming it and the rule.
TEST(ObjFiles, TheFilesAModelNamesFollowOneRule) {
    const io_test::TempDir dir("mtl-rule");
    fs::create_directories(dir.path() / "sub");
    io_test::write_file(dir.path() / "shared.mtl", "newmtl x\nKd 0 1 0\n");
    io_test::write_file(dir.path() / "sub" / "up.obj", "mtllib ../shared.mtl\n" + kSquare + "usemtl x\nf 1 2 3\n");
    const Model up = app::load_obj(dir.path() / "sub" / "up.obj");
    ASSERT_EQ(up.materials.size(), 1u);
    EXPECT_EQ(up.materials[0].base_color, glm::vec3(0, 1, 0)) << "a ../ material library";

    const std::string rule = "a model names its files relative to its own folder (docs/scene.md)";
    const auto error_of = [](const fs::path& obj) {
        try {
            app::load_obj(obj);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("loaded");
    };
    const std::string mtl = (dir.path() / "shared.mtl").string();
    io_test::write_file(dir.path() / "abs.obj", "mtllib " + mtl + "\n" + kSquare + "f 1 2 3\n");
    EXPECT_EQ(error_of(dir.path() / "abs.obj"), (dir.path() / "abs.obj").string() + ":1: material library '" + mtl + "' is an absolute path; " + rule);
    io_test::write_file(dir.path() / "uri.obj", "mtllib file:///etc/shared.mtl\n" + kSquare + "f 1 2 3\n");
    EXPECT_EQ(error_of(dir.path() / "uri.obj"), (dir.path() / "uri.obj").string() + ":1: material library 'file:///etc/shared.mtl' is a file: URI; " + rule);
    io_test::write_file(dir.path() / "tex.ppm", "P3\n1 1\n255\n255 0 0\n");
    io_test::write_file(dir.path() / "abs_map.mtl", "newmtl x\nKd 1 1 1\nmap_Kd " + (dir.path() / "tex.ppm").string() + "\n");
    io_test::write_file(dir.path() / "map.obj", "mtllib abs_map.mtl\n" + kSquare + "usemtl x\nf 1 2 3\n");
    EXPECT_EQ(error_of(dir.path() / "map.obj"),
              (dir.path() / "abs_map.mtl").string() + ":3: texture '" + (dir.path() / "tex.ppm").string() + "' is an absolute path; " + rule);
}

// [SECTION] The bad/ corpus

struct BadObj {
    const char* file;
    int triangles;          // -1: must fail
    const char* message;    // for failures: what follows "<path>", exactly
};

const BadObj kBadObjs[] = {
    {"empty.obj", -1, ": no geometry (no faces, lines or points)"},
    {"garbage_binary.obj", -1, nullptr},
    {"obj_crlf_tabs_comments.obj", 1, nullptr},
    {"obj_degenerate_collinear.obj", 1, nullptr},
    {"obj_degenerate_repeated_index.obj", 2, nullptr},
    {"obj_face_bad_tokens.obj", -1, ":5: bad number 'x' in 'v' statement"},
    {"obj_face_index_past_end.obj", -1, ":5: face index 4 out of range 1..3"},
    {"obj_face_index_zero.obj", -1, ":5: face index 0 out of range 1..3"},
    {"obj_face_missing_vertices.obj", -1, ":5: face with 2 vertices (needs at least 3)"},
    {"obj_face_negative_out_of_range.obj", -1, ":6: face index -4 out of range -3..-1"},
    {"obj_faces_before_vertices.obj", -1, ":2: face index 1 out of range: no 'v' defined before this line"},
    {"obj_huge_coordinates.obj", 2, nullptr},
    {"obj_mixed_face_formats.obj", 5, nullptr},
    {"obj_mixed_formats_within_face.obj", 1, nullptr},
    {"obj_nan_inf_positions.obj", 1, nullptr},
    {"obj_quads_and_ngons.obj", 14, nullptr},
    {"obj_tiny_coordinates.obj", 1, nullptr},
    {"obj_vt_vn_out_of_range.obj", 1, nullptr},
};

TEST(ObjCorpus, EveryBadFileFailsCleanlyOrLoadsWhatIsValid) {
    REQUIRE_SHARED_DATA();
    std::size_t seen = 0;
    for (const BadObj& bad : kBadObjs) {
        const fs::path path = io_test::models_dir() / "bad" / bad.file;
        SCOPED_TRACE(bad.file);
        ++seen;
        if (bad.triangles < 0) {
            try {
                app::load_obj(path);
                ADD_FAILURE() << "loaded";
            } catch (const InputError& e) {
                const std::string message = e.what();
                EXPECT_EQ(message.rfind(path.string(), 0), 0u) << message;
                EXPECT_EQ(message.find('\n'), std::string::npos) << message;
                if (bad.message) {
                    EXPECT_EQ(message, path.string() + bad.message);
                }
            }
        } else {
            const Model m = app::load_obj(path);
            EXPECT_EQ(io_test::triangle_count(m), static_cast<std::size_t>(bad.triangles));
            io_test::expect_well_formed(m);
        }
    }
    // Every .obj in bad/ is in the table.
    std::size_t on_disk = 0;
    for (const auto& entry : fs::directory_iterator(io_test::models_dir() / "bad")) on_disk += entry.path().extension() == ".obj";
    EXPECT_EQ(seen, on_disk);
}

TEST(ObjCorpus, QuadsAndNgonsHaveTheExpectedArea) {
    REQUIRE_SHARED_DATA();
    const Model m = app::load_obj(io_test::models_dir() / "bad" / "obj_quads_and_ngons.obj");
    ASSERT_EQ(m.meshes.size(), 4u);
    EXPECT_EQ(m.meshes[0].name, "quad");
    EXPECT_NEAR(io_test::triangle_area(m.meshes[0]), 1.0, 1e-6);
    EXPECT_NEAR(io_test::triangle_area(m.meshes[1]), 0.6495, 1e-3);
    EXPECT_NEAR(io_test::triangle_area(m.meshes[2]), 3.0, 1e-6);
    EXPECT_NEAR(io_test::triangle_area(m.meshes[3]), 3.0, 1e-6);
}

TEST(ObjCorpus, NanInfFileKeepsTheFiniteFace) {
    REQUIRE_SHARED_DATA();
    const Model m = app::load_obj(io_test::models_dir() / "bad" / "obj_nan_inf_positions.obj");
    ASSERT_EQ(io_test::triangle_count(m), 1u);
    const auto& mesh = m.meshes[0];
    for (const glm::vec3& p : mesh.positions) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    EXPECT_TRUE(has_warning(m, "5 vertices with NaN or infinite coordinates; 2 faces"));
}

TEST(ObjCorpus, MixedFormatsWithinAFaceKeepUvsDropNormals) {
    REQUIRE_SHARED_DATA();
    const Model m = app::load_obj(io_test::models_dir() / "bad" / "obj_mixed_formats_within_face.obj");
    EXPECT_EQ(m.meshes[0].uvs.size(), 3u);
    EXPECT_TRUE(m.meshes[0].normals.empty());
    EXPECT_TRUE(has_warning(m, "corners have no normal"));
    EXPECT_TRUE(has_warning(m, "corners have no texture coordinate"));
}

TEST(ObjCorpus, DegenerateAndExtremeFilesFitWithoutNaN) {
    REQUIRE_SHARED_DATA();
    for (const char* file : {"obj_huge_coordinates.obj", "obj_tiny_coordinates.obj", "obj_degenerate_collinear.obj"}) {
        SCOPED_TRACE(file);
        Model m = app::load_obj(io_test::models_dir() / "bad" / file);
        for (app::Mesh& mesh : m.meshes) app::compute_normals(mesh);
        ASSERT_TRUE(app::auto_fit(m));
        for (const app::Mesh& mesh : m.meshes) {
            for (const glm::vec3& p : mesh.positions) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
            for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
        }
    }
}

// [SECTION] Real models and seed data

struct RealObj {
    const char* path;  // under shared/
    std::size_t meshes, triangles;
    glm::vec3 min, max;  // of the `v` lines (every vertex is in use in these files)
};

const RealObj kRealObjs[] = {
    {"models/obj/cube.obj", 6, 12, {0, 0, 0}, {2, 2, 2}},
    {"models/obj/cornell_box.obj", 8, 36, {0, 0, 0}, {556, 548.8f, 559.2f}},
    {"models/obj/catmark_torus_creases0.obj", 1, 64, {-1.25052f, -1.25052f, -0.353553f}, {1.25052f, 1.25052f, 0.353553f}},
    {"seed_data/cube.obj", 1, 12, {-0.348568f, -0.348568f, -0.348568f}, {0.348568f, 0.348568f, 0.348569f}},
    {"seed_data/plane.obj", 1, 2, {-1, 0, -1}, {1, 0, 1}},
    {"seed_data/monkey_head.obj", 1, 967, {-0.415327f, -0.184939f, -0.258689f}, {0.415327f, 0.413132f, 0.258689f}},
    {"seed_data/dino.obj", 0, 11460, {-0.975307f, -0.46414f, -0.190996f}, {0.659344f, 0.339474f, 0.193637f}},
};

TEST(ObjCorpus, RealModelsAndSeedData) {
    REQUIRE_SHARED_DATA();
    for (const RealObj& real : kRealObjs) {
        SCOPED_TRACE(real.path);
        const Model m = app::load_obj(io_test::shared_dir() / real.path);
        io_test::expect_well_formed(m);
        EXPECT_EQ(io_test::triangle_count(m), real.triangles);
        if (real.meshes) {
            EXPECT_EQ(m.meshes.size(), real.meshes);
        }
        const app::Bounds b = app::model_bounds(m);
        for (int a = 0; a < 3; ++a) {
            EXPECT_NEAR(b.min[a], real.min[a], 1e-5f * std::max(1.0f, std::abs(real.min[a])));
            EXPECT_NEAR(b.max[a], real.max[a], 1e-5f * std::max(1.0f, std::abs(real.max[a])));
        }
    }
}

TEST(ObjCorpus, CubeMaterialsComeFromItsMtl) {
    REQUIRE_SHARED_DATA();
    const Model m = app::load_obj(io_test::models_dir() / "obj" / "cube.obj");
    ASSERT_EQ(m.meshes.size(), 6u);
    EXPECT_EQ(m.meshes[1].name, "back cube");
    const auto colour_of = [&](std::size_t mesh) { return m.materials[static_cast<std::size_t>(m.meshes[mesh].material)].base_color; };
    EXPECT_EQ(colour_of(0), glm::vec3(1, 1, 1));
    EXPECT_EQ(colour_of(1), glm::vec3(1, 1, 1));  // "expects white material": usemtl carries over groups
    EXPECT_EQ(colour_of(2), glm::vec3(1, 0, 0));
    EXPECT_EQ(colour_of(4), glm::vec3(0, 1, 0));
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

TEST(ObjCorpus, TorusWithoutNormalLinesLoadsWithAWarningAndNoNormals) {
    REQUIRE_SHARED_DATA();
    const Model m = app::load_obj(io_test::models_dir() / "obj" / "catmark_torus_creases0.obj");
    EXPECT_TRUE(m.meshes[0].normals.empty());
    EXPECT_EQ(m.meshes[0].uvs.size(), m.meshes[0].positions.size());
    EXPECT_TRUE(has_warning(m, "vn index 1 out of range: no 'vn' defined before this line"));
}

TEST(ObjCorpus, SeedDinoAsTheHandoutLoadsIt) {
    REQUIRE_SHARED_DATA();
    Model m = app::load_obj(io_test::seed_dir() / "dino.obj");
    EXPECT_TRUE(has_warning(m, "material library 'steg.mtl' not found"));
    std::size_t with_uvs = 0;
    for (const app::Mesh& mesh : m.meshes) with_uvs += !mesh.uvs.empty();
    EXPECT_EQ(with_uvs, m.meshes.size());
    app::Mesh dino = app::flatten(m);
    EXPECT_EQ(dino.triangles.size(), 11460u);
    EXPECT_EQ(dino.uvs.size(), dino.positions.size());
    app::compute_normals(dino);
    app::apply_rotation(dino, {0, 1, 0}, -0.785398163f);
    app::apply_translation(dino, {0, 0, -1.5f});
    for (const glm::vec3& n : dino.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

}  // namespace
