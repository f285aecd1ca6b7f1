// The glTF loader on the real corpus (triangle counts and world bounds as docs/conventions.md, "glTF loader" defines
// them, node transforms, cameras, sparse data, textures at known uvs, KHR_texture_transform end to end), on the bad/
// corpus (one-line errors that start with the file name), and on small files written here for what the corpus lacks
// (interleaved and normalized data, strips and fans, lights, u8 indices).
#include "app/io/gltf_loader.h"
#include "app/scene/error.h"
#include "app/scene/mesh_bounds.h"

#include "io_test_support.h"

#include "raster/texture.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace {

using app::InputError;
using app::Model;
namespace fs = std::filesystem;

fs::path gltf(const std::string& relative) { return io_test::models_dir() / "gltf" / relative; }

bool has_warning(const Model& m, const std::string& part) {
    return std::any_of(m.warnings.begin(), m.warnings.end(), [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

const app::Mesh* mesh_named(const Model& m, const std::string& name) {
    for (const app::Mesh& mesh : m.meshes)
        if (mesh.name == name) return &mesh;
    return nullptr;
}

const app::Material* material_named(const Model& m, const std::string& name) {
    for (const app::Material& material : m.materials)
        if (material.name == name) return &material;
    return nullptr;
}

// [SECTION] The real corpus

struct RealGltf {
    const char* file;
    std::size_t triangles;  // drawn: a mesh instanced by two nodes counts twice
    glm::vec3 min, max;     // world bounds of the default scene (docs/conventions.md, 3 significant digits)
};

const RealGltf kRealGltfs[] = {
    {"Avocado/Avocado.gltf", 682, {-0.0213f, -4.77e-05f, -0.0138f}, {0.0213f, 0.0628f, 0.0138f}},
    {"Box/Box.glb", 12, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}},
    {"BoxTextured/BoxTextured.glb", 12, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}},
    {"BoxVertexColors/BoxVertexColors.glb", 12, {-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}},
    {"BrainStem/BrainStem.glb", 61666, {-1.25f, -0.00054f, -0.341f}, {1.16f, 1.83f, 0.256f}},
    {"Cameras/Cameras.gltf", 2, {0, 0, -0.708f}, {1, 0.707f, 0}},
    {"CesiumMilkTruck/CesiumMilkTruck.glb", 3624, {-2.43f, 0.00145f, -1.4f}, {2.44f, 2.58f, 1.4f}},
    {"DamagedHelmet/DamagedHelmet.glb", 15452, {-0.947f, -0.901f, -1.19f}, {0.942f, 0.901f, 0.813f}},
    {"Duck/Duck.glb", 4212, {-0.693f, 0.0993f, -0.613f}, {0.962f, 1.64f, 0.539f}},
    {"NormalTangentTest/NormalTangentTest.glb", 7774, {-1.11f, -1.2f, -0.01f}, {1.11f, 0.95f, 0.0805f}},
    {"RiggedSimple/RiggedSimple.glb", 188, {-1, -4.58f, -1}, {1, 4.58f, 1}},
    {"SimpleMeshes/SimpleMeshes.gltf", 2, {0, 0, 0}, {2, 1, 0}},
    {"SimpleSparseAccessor/SimpleSparseAccessor.gltf", 12, {0, 0, 0}, {6, 4, 0}},
    {"TextureCoordinateTest/TextureCoordinateTest.gltf", 10, {-1.2f, -1.2f, -4.35e-07f}, {1.2f, 1.2f, 0.0526f}},
    {"TextureSettingsTest/TextureSettingsTest.glb", 72, {-5.16f, -5.62f, -0.15f}, {5.16f, 4.45f, 0.1f}},
    {"TextureTransformTest/TextureTransformTest.gltf", 24, {-1.6f, -1.14f, 0}, {1.6f, 1.05f, 0.01f}},
    {"Triangle/Triangle.gltf", 1, {0, 0, 0}, {1, 1, 0}},
    {"TriangleWithoutIndices/TriangleWithoutIndices.gltf", 1, {0, 0, 0}, {1, 1, 0}},
};

void expect_near_3_digits(float actual, float expected) {
    EXPECT_NEAR(actual, expected, 0.006f * std::max(std::abs(expected), 0.01f)) << "expected " << expected;
}

TEST(GltfCorpus, EveryRealModelLoadsWithItsTrianglesAndBounds) {
    REQUIRE_SHARED_DATA();
    for (const RealGltf& real : kRealGltfs) {
        SCOPED_TRACE(real.file);
        const Model m = app::load_gltf(gltf(real.file));
        io_test::expect_well_formed(m);
        EXPECT_EQ(io_test::triangle_count(m), real.triangles);
        const app::Bounds b = app::model_bounds(m);
        for (int a = 0; a < 3; ++a) {
            expect_near_3_digits(b.min[a], real.min[a]);
            expect_near_3_digits(b.max[a], real.max[a]);
        }
        for (const std::string& w : m.warnings) EXPECT_EQ(w.find('\n'), std::string::npos);
    }
}

TEST(GltfCorpus, PrimitiveModesBecomeTrianglesLinesAndPoints) {
    REQUIRE_SHARED_DATA();
    // 00-06: POINTS, LINES, LINE_LOOP, LINE_STRIP, TRIANGLE_STRIP, TRIANGLE_FAN, TRIANGLES without indices;
    // 07-13 the same with u32 indices; 14 and 15 TRIANGLES with u8 and u16 indices.
    struct Expected {
        std::size_t points, lines, triangles;
    };
    for (int i = 0; i < 16; ++i) {
        const std::string name = std::string("AssetGenerator_Mesh_PrimitiveMode/Mesh_PrimitiveMode_") + (i < 10 ? "0" : "") +
                                 std::to_string(i) + ".gltf";
        SCOPED_TRACE(name);
        const Model m = app::load_gltf(gltf(name));
        io_test::expect_well_formed(m);
        ASSERT_EQ(m.meshes.size(), 1u);
        const app::Mesh& mesh = m.meshes[0];
        const int mode = i < 14 ? i % 7 : 6;
        EXPECT_EQ(mesh.points.empty(), mode != 0);
        EXPECT_EQ(mesh.lines.empty(), mode < 1 || mode > 3);
        EXPECT_EQ(mesh.triangles.size(), mode >= 4 ? 2u : 0u);
        if (mode == 2) {
            EXPECT_EQ(mesh.lines.front().x, mesh.lines.back().y);  // the loop closes
        }
        const app::Bounds b = app::model_bounds(m);
        EXPECT_EQ(b.min, glm::vec3(-0.5f, -0.5f, 0.0f));
        EXPECT_EQ(b.max, glm::vec3(0.5f, 0.5f, 0.0f));
        // Strips and fans keep the front faces counter-clockwise (+Z here, towards the viewer).
        for (const glm::uvec3& t : mesh.triangles)
            EXPECT_GT(glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]).z, 0.0f);
        EXPECT_NEAR(io_test::triangle_area(mesh), mode >= 4 ? 1.0 : 0.0, 1e-6);
    }
}

TEST(GltfCorpus, NodeTransformsComposeDownTheHierarchy) {
    REQUIRE_SHARED_DATA();
    const Model simple = app::load_gltf(gltf("SimpleMeshes/SimpleMeshes.gltf"));
    ASSERT_EQ(simple.meshes.size(), 2u);
    EXPECT_EQ(simple.meshes[0].world_from_model, glm::mat4(1.0f));
    EXPECT_EQ(simple.meshes[1].world_from_model, glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)));
    EXPECT_EQ(simple.meshes[0].normals.size(), 3u);

    // Box: a matrix node (y-up to z-up swap) above the mesh node.
    const Model box = app::load_gltf(gltf("Box/Box.glb"));
    ASSERT_EQ(box.meshes.size(), 1u);
    const glm::mat4& m = box.meshes[0].world_from_model;
    EXPECT_EQ(m * glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, -1, 0));
    EXPECT_EQ(m * glm::vec4(0, 0, 1, 0), glm::vec4(0, 1, 0, 0));

    // TextureTransformTest: children translate and scale relative to their parent.
    const Model tt = app::load_gltf(gltf("TextureTransformTest/TextureTransformTest.gltf"));
    ASSERT_EQ(tt.meshes.size(), 12u);
    const glm::vec4 marker = tt.meshes[4].world_from_model * glm::vec4(0, 0, 0, 1);  // "Rotation - Correct"
    EXPECT_NEAR(marker.x, -1.1f - 0.0790482f, 1e-5f);
    EXPECT_NEAR(marker.y, -0.55f - 0.516267f, 1e-5f);
    EXPECT_NEAR(tt.meshes[4].world_from_model[0][0], 0.15f, 1e-6f);
}

TEST(GltfCorpus, CamerasWithNodeTransforms) {
    REQUIRE_SHARED_DATA();
    const Model m = app::load_gltf(gltf("Cameras/Cameras.gltf"));
    ASSERT_EQ(m.cameras.size(), 2u);
    const app::CameraDesc& p = m.cameras[0];
    EXPECT_TRUE(p.perspective);
    EXPECT_FLOAT_EQ(p.yfov, 0.7f);
    EXPECT_FLOAT_EQ(p.aspect, 1.0f);
    EXPECT_FLOAT_EQ(p.znear, 0.01f);
    EXPECT_FLOAT_EQ(p.zfar, 100.0f);
    EXPECT_EQ(glm::vec3(p.world_from_camera[3]), glm::vec3(0.5f, 0.5f, 3.0f));
    const app::CameraDesc& o = m.cameras[1];
    EXPECT_FALSE(o.perspective);
    EXPECT_FLOAT_EQ(o.xmag, 1.0f);
    EXPECT_FLOAT_EQ(o.ymag, 1.0f);
    // The mesh node's rotation quaternion (-0.383, 0, 0, 0.92375) tilts the quad about x by about -45 degrees.
    const glm::vec4 up = m.meshes[0].world_from_model * glm::vec4(0, 1, 0, 0);
    EXPECT_NEAR(up.y, std::cos(std::numbers::pi_v<float> / 4), 2e-3f);
    EXPECT_NEAR(up.z, -std::sin(std::numbers::pi_v<float> / 4), 2e-3f);
    const Model duck = app::load_gltf(gltf("Duck/Duck.glb"));
    ASSERT_EQ(duck.cameras.size(), 1u);
    EXPECT_TRUE(duck.cameras[0].perspective);
}

TEST(GltfCorpus, SparseAccessorSubstitutesItsValues) {
    REQUIRE_SHARED_DATA();
    const Model m = app::load_gltf(gltf("SimpleSparseAccessor/SimpleSparseAccessor.gltf"));
    ASSERT_EQ(m.meshes.size(), 1u);
    const auto& p = m.meshes[0].positions;
    ASSERT_EQ(p.size(), 14u);
    EXPECT_EQ(p[8], glm::vec3(1, 2, 0));
    EXPECT_EQ(p[10], glm::vec3(3, 3, 0));
    EXPECT_EQ(p[12], glm::vec3(5, 4, 0));
    EXPECT_EQ(p[9], glm::vec3(2, 1, 0));  // untouched base data
}

TEST(GltfCorpus, TextureCoordinateTestPutsUvOriginWhereTheImageSaysTopLeft) {
    REQUIRE_SHARED_DATA();
    const Model m = app::load_gltf(gltf("TextureCoordinateTest/TextureCoordinateTest.gltf"));
    ASSERT_EQ(m.textures.size(), 1u);  // five materials share one image, decoded once
    const app::TextureImage& image = m.textures[0];
    ASSERT_EQ(image.texels.width(), 512);
    EXPECT_TRUE(image.srgb);
    // Pixel (12, 12) near the top-left corner is a black checker square, (20, 12) white, (0, 0) white.
    EXPECT_EQ(image.texels(12, 12), (raster::Rgba8{0, 0, 0, 255}));
    EXPECT_EQ(image.texels(20, 12), (raster::Rgba8{255, 255, 255, 255}));
    // The "TopLeft" quad's corner at (1.2, 1.2) has glTF uv (0, 0): rendu's (0, 1), the top-left of the image.
    const app::Mesh* top_left = mesh_named(m, "TopLeftMesh");
    ASSERT_NE(top_left, nullptr);
    const auto corner = std::find(top_left->positions.begin(), top_left->positions.end(), glm::vec3(1.2f, 1.2f, 0.0f));
    ASSERT_NE(corner, top_left->positions.end());
    EXPECT_EQ(top_left->uvs[static_cast<std::size_t>(corner - top_left->positions.begin())], glm::vec2(0.0f, 1.0f));
    const raster::Texture2D texture(image.texels, raster::TexelEncoding::Srgb);
    const raster::Sampler nearest{raster::TextureFilter::Nearest, raster::TextureWrap::Repeat, raster::TextureWrap::Repeat};
    EXPECT_EQ(texture.sample({12.5f / 512, 1.0f - 12.5f / 512}, nearest), glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(texture.sample({20.5f / 512, 1.0f - 12.5f / 512}, nearest), glm::vec4(1, 1, 1, 1));
    const app::Material* material = material_named(m, "TopLeftMaterial");
    ASSERT_NE(material, nullptr);
    EXPECT_EQ(material->base_color, glm::vec3(1, 1, 0));
    EXPECT_TRUE(material->double_sided);
    EXPECT_EQ(material->filter, app::Filter::Trilinear);  // minFilter NEAREST_MIPMAP_LINEAR
}

TEST(GltfCorpus, BoxTexturedAndVertexColors) {
    REQUIRE_SHARED_DATA();
    const Model box = app::load_gltf(gltf("BoxTextured/BoxTextured.glb"));
    ASSERT_EQ(box.textures.size(), 1u);
    EXPECT_EQ(box.textures[0].texels.width(), 256);
    EXPECT_EQ(box.textures[0].texels(0, 0), (raster::Rgba8{212, 212, 212, 255}));
    EXPECT_EQ(box.textures[0].texels(100, 100), (raster::Rgba8{255, 255, 255, 255}));
    EXPECT_EQ(box.materials[0].base_color_texture, 0);
    EXPECT_EQ(box.meshes[0].uvs.size(), box.meshes[0].positions.size());
    for (const glm::vec2& uv : box.meshes[0].uvs) EXPECT_TRUE(uv.x >= 0.0f && uv.x <= 6.0f && uv.y >= -5.0f && uv.y <= 1.0f);

    const Model colored = app::load_gltf(gltf("BoxVertexColors/BoxVertexColors.glb"));
    ASSERT_EQ(colored.meshes[0].colors.size(), colored.meshes[0].positions.size());
    for (const glm::vec3& c : colored.meshes[0].colors) EXPECT_TRUE(c.r >= 0.0f && c.r <= 1.0f && c.g >= 0.0f && c.b <= 1.0f);
}

TEST(GltfCorpus, SamplerWrapModesReachTheMaterials) {
    REQUIRE_SHARED_DATA();
    const Model m = app::load_gltf(gltf("TextureSettingsTest/TextureSettingsTest.glb"));
    const app::Material* mirror_t = material_named(m, "TextureMirrorMaterialT");
    ASSERT_NE(mirror_t, nullptr);
    EXPECT_EQ(mirror_t->wrap_s, app::Wrap::Repeat);
    EXPECT_EQ(mirror_t->wrap_t, app::Wrap::MirroredRepeat);
    const app::Material* mirror_s = material_named(m, "TextureMirrorMaterialS");
    ASSERT_NE(mirror_s, nullptr);
    EXPECT_EQ(mirror_s->wrap_s, app::Wrap::MirroredRepeat);
    EXPECT_EQ(mirror_s->wrap_t, app::Wrap::Repeat);
    std::size_t clamped = 0;
    for (const app::Material& mat : m.materials) clamped += mat.wrap_s == app::Wrap::ClampToEdge || mat.wrap_t == app::Wrap::ClampToEdge;
    EXPECT_GE(clamped, 2u);
}

TEST(GltfCorpus, ExternalFilesAndJpegTextures) {
    REQUIRE_SHARED_DATA();
    const Model avocado = app::load_gltf(gltf("Avocado/Avocado.gltf"));
    ASSERT_EQ(avocado.textures.size(), 1u);  // only the base colour image is decoded
    EXPECT_EQ(avocado.textures[0].texels.width(), 2048);
    EXPECT_NE(avocado.textures[0].source.find("Avocado_baseColor.png"), std::string::npos);
    const Model helmet = app::load_gltf(gltf("DamagedHelmet/DamagedHelmet.glb"));
    ASSERT_EQ(helmet.textures.size(), 1u);
    EXPECT_EQ(helmet.textures[0].texels.width(), 2048);
    EXPECT_TRUE(avocado.warnings.empty() && helmet.warnings.empty());
}

// KHR_texture_transform, end to end: rendu's flipped uvs with the converted transform must sample the same texels
// as glTF's own convention (v down, the spec's matrix) does on the raw file data.
glm::vec2 gltf_transform(glm::vec2 uv, glm::vec2 offset, float rotation, glm::vec2 scale) {
    const glm::vec2 s = scale * uv;
    const float c = std::cos(rotation), n = std::sin(rotation);
    return offset + glm::vec2(c * s.x + n * s.y, -n * s.x + c * s.y);  // the spec's mat3(c, -s, 0, s, c, 0, ...)
}

TEST(GltfCorpus, TextureTransformMatchesTheSpecInGltfSpace) {
    REQUIRE_SHARED_DATA();
    const Model m = app::load_gltf(gltf("TextureTransformTest/TextureTransformTest.gltf"));
    struct Case {
        const char* material;
        glm::vec2 offset;
        float rotation;
        glm::vec2 scale;
    };
    const Case cases[] = {{"Offset U", {0.5f, 0}, 0, {1, 1}},
                          {"Offset V", {0, 0.5f}, 0, {1, 1}},
                          {"Rotation", {0, 0}, 0.39269908f, {1, 1}},
                          {"Scale", {0, 0}, 0, {1.5f, 1.5f}},
                          {"All", {-0.2f, -0.1f}, 0.3f, {1.5f, 1.5f}}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.material);
        const app::Material* material = material_named(m, c.material);
        ASSERT_NE(material, nullptr);
        EXPECT_TRUE(material->has_uv_transform());
        for (float u = -0.5f; u <= 1.5f; u += 0.25f)
            for (float v = -0.5f; v <= 1.5f; v += 0.25f) {
                const glm::vec2 ours = material->transform_uv({u, 1.0f - v});
                const glm::vec2 theirs = gltf_transform({u, v}, c.offset, c.rotation, c.scale);
                EXPECT_NEAR(ours.x, theirs.x, 1e-5f);
                EXPECT_NEAR(ours.y, 1.0f - theirs.y, 1e-5f);
            }
    }
}

TEST(GltfCorpus, TextureTransformOffsetsShowTheCheckedQuadrants) {
    REQUIRE_SHARED_DATA();
    // UV.png: yellow "not applied" top-left, green "U" top-right, blue "V" bottom-left, cyan "UV" bottom-right.
    const Model m = app::load_gltf(gltf("TextureTransformTest/TextureTransformTest.gltf"));
    struct Case {
        const char* mesh;
        raster::Rgba8 expected;
    };
    const Case cases[] = {{"Offset U", {0, 192, 0, 255}}, {"Offset V", {0, 0, 192, 255}}, {"Offset UV", {0, 192, 192, 255}}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.mesh);
        const app::Mesh* mesh = mesh_named(m, c.mesh);
        ASSERT_NE(mesh, nullptr);
        const app::Material& material = m.materials[static_cast<std::size_t>(mesh->material)];
        const raster::Texture2D texture(m.textures[static_cast<std::size_t>(material.base_color_texture)].texels);
        // A point just inside the quad's corner whose uv is the quadrant's corner.
        const auto corner = std::max_element(mesh->uvs.begin(), mesh->uvs.end(), [](glm::vec2 a, glm::vec2 b) { return a.y - a.x < b.y - b.x; });
        const glm::vec2 uv = *corner + glm::vec2(0.05f, -0.05f);
        const glm::vec4 untransformed = texture.sample(uv, material.sampler());
        EXPECT_EQ(raster::to_rgba8(glm::vec3(untransformed)), (raster::Rgba8{192, 192, 0, 255}));
        const glm::vec4 transformed = texture.sample(material.transform_uv(uv), material.sampler());
        EXPECT_EQ(raster::to_rgba8(glm::vec3(transformed)), c.expected);
    }
}

TEST(GltfCorpus, TextureTransformRotationPointsTheArrowAtTheCorrectMarker) {
    REQUIRE_SHARED_DATA();
    const Model m = app::load_gltf(gltf("TextureTransformTest/TextureTransformTest.gltf"));
    const app::Mesh* quad = mesh_named(m, "Rotation");
    ASSERT_NE(quad, nullptr);
    const app::Material& material = m.materials[static_cast<std::size_t>(quad->material)];
    const raster::Texture2D arrow(m.textures[static_cast<std::size_t>(material.base_color_texture)].texels);
    // The quad spans [-0.5, 0.5]^2 in its node's space with uv = position + 0.5 (checked at the corners).
    for (std::size_t i = 0; i < quad->positions.size(); ++i)
        EXPECT_EQ(quad->uvs[i], glm::vec2(quad->positions[i]) + glm::vec2(0.5f));
    // Centroid of the arrow's dark texels as drawn on the quad.
    glm::dvec2 sum(0.0);
    int dark = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x) {
            const glm::vec2 p((x + 0.5f) / 200 - 0.5f, (y + 0.5f) / 200 - 0.5f);
            if (arrow.sample(material.transform_uv(p + glm::vec2(0.5f)), material.sampler()).r < 0.5f) {
                sum += glm::dvec2(p);
                ++dark;
            }
        }
    ASSERT_GT(dark, 100);
    const glm::dvec2 centroid = sum / static_cast<double>(dark);
    // Marker nodes, in the quad's node space: correct (-0.079, -0.516), rotated the wrong way (0.516, 0.079).
    const double to_correct = glm::length(centroid - glm::dvec2(-0.0790482, -0.516267));
    const double to_error = glm::length(centroid - glm::dvec2(0.516267, 0.0790482));
    EXPECT_LT(to_correct, to_error) << "arrow centroid (" << centroid.x << ", " << centroid.y << ")";
}

// [SECTION] The bad/ corpus

struct BadGltf {
    const char* file;
    const char* message_part;  // nullptr: the file must load
};

const BadGltf kBadGltfs[] = {
    {"control_valid_triangle.gltf", nullptr},
    {"control_valid_triangle.glb", nullptr},
    {"empty.gltf", "empty file"},
    {"empty.glb", "empty file"},
    {"garbage_binary.gltf", "parse error"},
    {"text_not_json.gltf", "parse error"},
    {"gltf_truncated_json.gltf", "parse error"},
    {"glb_bad_magic.glb", "magic"},
    {"glb_header_length_too_big.glb", "Invalid glTF binary"},
    {"glb_json_chunk_length_huge.glb", "Invalid glTF binary"},
    {"glb_truncated_in_bin.glb", "Invalid glTF binary"},
    {"glb_truncated_in_header.glb", "Too short"},
    {"glb_truncated_in_json.glb", "Invalid glTF binary"},
    {"gltf_accessor_count_overflows_view.gltf", "accessor 0: 1000000 x VEC3 float at byteOffset 0 (stride 12) run past the end of bufferView"},
    {"gltf_accessor_offset_out_of_range.gltf", "accessor 0: 3 x VEC3 float at byteOffset 4096"},
    {"gltf_bad_accessor_index.gltf", "mesh 0 primitive 0: attribute POSITION refers to accessor 42, but the file has 2 accessors"},
    {"gltf_bad_base64.gltf", "Failed to decode"},
    {"gltf_buffer_bytelength_mismatch.gltf", "Failed to decode"},
    {"gltf_bufferview_past_buffer.gltf", "run past the end of buffer 0"},
    {"gltf_index_65535_u16.gltf", "index 65535 at element"},
    {"gltf_index_past_vertex_count.gltf", "index 7 at element"},
    {"gltf_missing_bin_file.gltf", "does_not_exist.bin"},
    {"gltf_nan_inf_positions.gltf", "NaN or infinite"},
    {"gltf_no_position.gltf", "no primitive has a POSITION attribute"},
    {"gltf_node_cycle.gltf", "node graph has a cycle"},
    {"gltf_version_1_0.gltf", "unsupported glTF version 1.0"},
};

TEST(GltfCorpus, EveryBadFileFailsWithOneLineNamingIt) {
    REQUIRE_SHARED_DATA();
    std::size_t seen = 0;
    for (const BadGltf& bad : kBadGltfs) {
        const fs::path path = io_test::models_dir() / "bad" / bad.file;
        SCOPED_TRACE(bad.file);
        ++seen;
        if (!bad.message_part) {
            const Model m = app::load_gltf(path);
            EXPECT_EQ(io_test::triangle_count(m), 1u);
            EXPECT_TRUE(m.warnings.empty());
            continue;
        }
        try {
            app::load_gltf(path);
            ADD_FAILURE() << "loaded";
        } catch (const InputError& e) {
            const std::string message = e.what();
            EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
            EXPECT_NE(message.find(bad.message_part), std::string::npos) << message;
        }
    }
    std::size_t on_disk = 0;
    for (const auto& entry : fs::directory_iterator(io_test::models_dir() / "bad"))
        on_disk += entry.path().extension() == ".gltf" || entry.path().extension() == ".glb";
    EXPECT_EQ(seen, on_disk);
}

// [SECTION] Files written here

std::string base64(const std::vector<std::uint8_t>& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t n = (std::uint32_t{bytes[i]} << 16) | (i + 1 < bytes.size() ? std::uint32_t{bytes[i + 1]} << 8 : 0) |
                                (i + 2 < bytes.size() ? bytes[i + 2] : 0);
        out += table[(n >> 18) & 63];
        out += table[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[n & 63] : '=';
    }
    return out;
}

template <class T>
void append(std::vector<std::uint8_t>& bytes, T value) {
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    bytes.insert(bytes.end(), raw, raw + sizeof(T));
}

Model load_text(const io_test::TempDir& dir, const std::string& json) {
    io_test::write_file(dir.path() / "model.gltf", json);
    return app::load_gltf(dir.path() / "model.gltf");
}

std::string load_error(const io_test::TempDir& dir, const std::string& json) {
    try {
        load_text(dir, json);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// Four vertices interleaved in one 20-byte stride: position f32x3, COLOR_0 u8x4 normalized, TEXCOORD_0 u16x2
// normalized; then u8 indices 0 1 2 3 for a strip.
std::vector<std::uint8_t> interleaved_quad() {
    std::vector<std::uint8_t> bytes;
    const float positions[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    for (int i = 0; i < 4; ++i) {
        append(bytes, positions[i][0]);
        append(bytes, positions[i][1]);
        append(bytes, 0.0f);
        for (std::uint8_t c : {std::uint8_t(255 * (i == 0)), std::uint8_t(51), std::uint8_t(0), std::uint8_t(255)}) append(bytes, c);
        append(bytes, static_cast<std::uint16_t>(positions[i][0] * 65535));
        append(bytes, static_cast<std::uint16_t>(positions[i][1] * 65535));
    }
    for (std::uint8_t i : {0, 1, 2, 3}) append(bytes, i);
    return bytes;  // 80 + 4 bytes
}

std::string quad_gltf(const std::string& mode, const std::string& extra_nodes = "", const std::string& extensions = "") {
    return R"({"asset": {"version": "2.0"},
  "buffers": [{"byteLength": 84, "uri": "data:application/octet-stream;base64,)" + base64(interleaved_quad()) + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 80, "byteStride": 20},
                  {"buffer": 0, "byteOffset": 80, "byteLength": 4}],
  "accessors": [{"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                {"bufferView": 0, "byteOffset": 12, "componentType": 5121, "normalized": true, "count": 4, "type": "VEC4"},
                {"bufferView": 0, "byteOffset": 16, "componentType": 5123, "normalized": true, "count": 4, "type": "VEC2"},
                {"bufferView": 1, "componentType": 5121, "count": 4, "type": "SCALAR"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1, "TEXCOORD_0": 2}, "indices": 3, "mode": )" + mode + R"(}]}],
  "nodes": [{"mesh": 0, "scale": [2, 2, 2], "children": [1]}, {"translation": [0, 0, 5], "camera": 0)" + extra_nodes + R"(}],
  "cameras": [{"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}}],
  "scenes": [{"nodes": [0]}], "scene": 0)" + extensions + "}";
}

TEST(GltfWritten, InterleavedNormalizedStripWithU8Indices) {
    const io_test::TempDir dir("strip");
    const Model m = load_text(dir, quad_gltf("5"));
    io_test::expect_well_formed(m);
    ASSERT_EQ(m.meshes.size(), 1u);
    const app::Mesh& mesh = m.meshes[0];
    ASSERT_EQ(mesh.triangles.size(), 2u);
    EXPECT_EQ(mesh.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(mesh.triangles[1], glm::uvec3(1, 3, 2));  // the odd triangle swaps to stay counter-clockwise
    EXPECT_NEAR(io_test::triangle_area(mesh), 1.0, 1e-6);
    ASSERT_EQ(mesh.colors.size(), 4u);
    EXPECT_EQ(mesh.colors[0], glm::vec3(1.0f, 0.2f, 0.0f));
    EXPECT_EQ(mesh.colors[1], glm::vec3(0.0f, 0.2f, 0.0f));
    ASSERT_EQ(mesh.uvs.size(), 4u);
    EXPECT_EQ(mesh.uvs[3], glm::vec2(1.0f, 0.0f));  // glTF (1, 1) -> rendu (1, 0)
    EXPECT_EQ(mesh.uvs[0], glm::vec2(0.0f, 1.0f));
    EXPECT_TRUE(mesh.normals.empty());
    // The camera's node is a child of the scaled mesh node.
    ASSERT_EQ(m.cameras.size(), 1u);
    EXPECT_EQ(glm::vec3(m.cameras[0].world_from_camera[3]), glm::vec3(0, 0, 10));
    EXPECT_EQ(m.cameras[0].zfar, 0.0f);  // no zfar: infinite
    const Model fan = load_text(dir, quad_gltf("6"));
    EXPECT_EQ(fan.meshes[0].triangles[1], glm::uvec3(0, 2, 3));
}

// The rule for the files a model names (app/io/model_files.h): relative to the model's folder, .. allowed; an absolute
// path, a file: URI or another scheme refused with a line naming the URI and the rule, however the model was named;
// the working folder is never searched.
TEST(GltfWritten, TheFilesAModelNamesFollowOneRule) {
    const io_test::TempDir dir("uris");
    const std::vector<std::uint8_t> bytes = interleaved_quad();
    io_test::write_file(dir.path() / "quad.bin", std::string(bytes.begin(), bytes.end()));
    const auto with_buffer = [](const std::string& uri) {
        std::string json = quad_gltf("4");
        const std::size_t at = json.find("\"uri\": \"data:");
        json.replace(at, json.find('"', at + 8) + 1 - at, "\"uri\": \"" + uri + "\"");
        return json;
    };
    EXPECT_EQ(load_text(dir, with_buffer("quad.bin")).meshes.size(), 1u);
    fs::create_directories(dir.path() / "sub");
    io_test::write_file(dir.path() / "sub" / "model.gltf", with_buffer("../quad.bin"));
    EXPECT_EQ(app::load_gltf(dir.path() / "sub" / "model.gltf").meshes.size(), 1u) << "a ../ path real assets use";

    const std::string model = (dir.path() / "model.gltf").string();
    const std::string absolute = (dir.path() / "quad.bin").string();
    const std::string rule = "a model names its files relative to its own folder (docs/scene.md)";
    EXPECT_EQ(load_error(dir, with_buffer(absolute)), model + ": URI '" + absolute + "' is an absolute path; " + rule);
    EXPECT_EQ(load_error(dir, with_buffer("file://" + absolute)), model + ": URI 'file://" + absolute + "' is a file: URI; " + rule);
    EXPECT_EQ(load_error(dir, with_buffer("https://example.com/quad.bin")),
              model + ": URI 'https://example.com/quad.bin' is a https: URI; rendu reads only files, and " + rule);
    // The same rule when the model is named relative to the working folder, from its own folder.
    io_test::write_file(dir.path() / "model.gltf", with_buffer(absolute));
    const fs::path before = fs::current_path();
    fs::current_path(dir.path());
    std::string relative_named;
    try {
        app::load_gltf("model.gltf");
    } catch (const InputError& e) {
        relative_named = e.what();
    }
    // Only in the working folder, not beside the model: not found, not read.
    fs::create_directories(dir.path() / "elsewhere");
    io_test::write_file(dir.path() / "elsewhere" / "model.gltf", with_buffer("quad.bin"));
    std::string cwd_only;
    try {
        app::load_gltf(dir.path() / "elsewhere" / "model.gltf");
    } catch (const InputError& e) {
        cwd_only = e.what();
    }
    fs::current_path(before);
    EXPECT_EQ(relative_named, "model.gltf: URI '" + absolute + "' is an absolute path; " + rule);
    EXPECT_NE(cwd_only.find("File not found : quad.bin"), std::string::npos) << cwd_only;

    // An image URI: the same rule.
    std::string image = quad_gltf("4");
    image.insert(image.size() - 1, R"(, "images": [{"uri": ")" + (dir.path() / "tex.png").string() + R"("}])");
    io_test::write_file(dir.path() / "tex.png", "not read");
    EXPECT_EQ(load_error(dir, image), model + ": URI '" + (dir.path() / "tex.png").string() + "' is an absolute path; " + rule);
}

TEST(GltfWritten, PunctualLights) {
    const io_test::TempDir dir("lights");
    const std::string lights = R"(, "extensionsUsed": ["KHR_lights_punctual"],
  "extensions": {"KHR_lights_punctual": {"lights": [
    {"type": "spot", "color": [1, 0.5, 0.25], "intensity": 40, "range": 9, "spot": {"innerConeAngle": 0.1, "outerConeAngle": 0.5}},
    {"type": "directional"}]}})";
    const Model m = load_text(dir, quad_gltf("4", R"(, "extensions": {"KHR_lights_punctual": {"light": 0}})", lights));
    ASSERT_EQ(m.lights.size(), 1u);
    const app::LightDesc& l = m.lights[0];
    EXPECT_EQ(l.kind, app::LightDesc::Kind::Spot);
    EXPECT_EQ(l.color, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_EQ(l.intensity, 40.0f);
    EXPECT_EQ(l.range, 9.0f);
    EXPECT_FLOAT_EQ(l.outer_cone, 0.5f);
    EXPECT_EQ(glm::vec3(l.world_from_light[3]), glm::vec3(0, 0, 10));
    EXPECT_TRUE(has_warning(m, "mesh 0 primitive 0: TRIANGLES with 4 indices, not a multiple of 3"));
}

TEST(GltfWritten, ValidationErrors) {
    const io_test::TempDir dir("invalid");
    const std::string path = (dir.path() / "model.gltf").string();
    std::string json = quad_gltf("4");
    // A node that is its own child.
    std::string cyclic = json;
    cyclic.replace(cyclic.find(R"("children": [1])"), 15, R"("children": [0])");
    EXPECT_EQ(load_error(dir, cyclic), path + ": node 0: node graph has a cycle (child 0 is its own ancestor)");
    std::string bad_stride = json;
    bad_stride.replace(bad_stride.find(R"("byteStride": 20)"), 16, R"("byteStride": 10)");
    // tinygltf checks this one itself; the message still comes out on one line after the path.
    EXPECT_EQ(load_error(dir, bad_stride), path + ": Invalid `byteStride' value. `byteStride' must be the multiple of 4 : 10");
    std::string bad_mode = json;
    bad_mode.replace(bad_mode.find(R"("mode": 4)"), 9, R"("mode": 9)");
    EXPECT_EQ(load_error(dir, bad_mode), path + ": mesh 0 primitive 0: mode 9 is not a glTF primitive mode");
    std::string required = json;
    required.insert(required.size() - 1, R"(, "extensionsRequired": ["KHR_draco_mesh_compression"])");
    EXPECT_EQ(load_error(dir, required), path + ": requires extension KHR_draco_mesh_compression, which rendu does not support");
    std::string int_indices = json;
    int_indices.replace(int_indices.find(R"("componentType": 5121, "count": 4, "type": "SCALAR")"), 21, R"("componentType": 5120)");
    EXPECT_EQ(load_error(dir, int_indices),
              path + ": accessor 3: indices of mesh 0 primitive 0 must be SCALAR unsigned byte, short or int, not SCALAR byte");
    std::string past_view = json;
    past_view.replace(past_view.find(R"("byteOffset": 16, "componentType")"), 16, R"("byteOffset": 17)");
    EXPECT_EQ(load_error(dir, past_view),
              path + ": accessor 2: 4 x VEC2 unsigned short at byteOffset 17 (stride 20) run past the end of bufferView 0 (80 bytes)");
    EXPECT_EQ(load_error(dir, "{}").rfind(path + ": ", 0), 0u);
}

}  // namespace
