// --export-gltf: the default scene written with tinygltf's writer and read back draws the same picture, and the
// shipped asset assets/models/default_scene.glb is exactly what the writer makes today.
#include "app/io/gltf_writer.h"
#include "app/io/image_io.h"
#include "app/io/model_loader.h"
#include "app/render/renderer.h"
#include "app/scene/default_scene.h"
#include "app/scene/model_cameras_lights.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

app::GltfExport export_default(bool binary) {
    const app::Scene scene = app::default_scene();
    return app::export_gltf(scene.model, scene.camera, scene.settings.light, scene.width, scene.height, binary);
}

app::Rgb8Image render(const app::Scene& scene) {
    raster::Framebuffer frame;
    app::render_frame(scene, scene.camera, scene.settings, frame);
    return app::to_rgb8(frame.color);
}

TEST(GltfExport, DefaultSceneRoundTripsThroughTheFileAndDrawsTheSamePicture) {
    const fs::path path = fs::path(RENDU_TEST_OUTPUT_DIR) / "default_scene_roundtrip.glb";
    fs::create_directories(path.parent_path());
    const app::GltfExport file = export_default(true);
    EXPECT_TRUE(file.warnings.empty());
    std::ofstream(path, std::ios::binary) << file.bytes;

    const app::Scene original = app::default_scene();
    app::Scene loaded;
    loaded.width = original.width;
    loaded.height = original.height;
    loaded.background = original.background;
    loaded.settings = original.settings;
    loaded.model = app::load_model(path);
    ASSERT_EQ(loaded.model.meshes.size(), original.model.meshes.size());
    for (std::size_t i = 0; i < loaded.model.meshes.size(); ++i) {
        EXPECT_EQ(loaded.model.meshes[i].positions, original.model.meshes[i].positions);
        // The loader renormalises normals: to the last bit, not always the same bits.
        ASSERT_EQ(loaded.model.meshes[i].normals.size(), original.model.meshes[i].normals.size());
        float worst_normal = 0.0f;
        for (std::size_t v = 0; v < loaded.model.meshes[i].normals.size(); ++v)
            worst_normal = std::max(worst_normal, glm::length(loaded.model.meshes[i].normals[v] - original.model.meshes[i].normals[v]));
        EXPECT_LT(worst_normal, 1e-6f);
        EXPECT_EQ(loaded.model.meshes[i].colors, original.model.meshes[i].colors);
        EXPECT_EQ(loaded.model.meshes[i].triangles, original.model.meshes[i].triangles);
    }
    ASSERT_EQ(loaded.model.cameras.size(), 1u);
    ASSERT_EQ(loaded.model.lights.size(), 1u);
    loaded.camera = app::camera_from_file(loaded.model.cameras[0], loaded.model);
    EXPECT_TRUE(app::use_file_light(loaded.model, loaded.settings.light).empty());
    EXPECT_EQ(loaded.settings.light.position, original.settings.light.position);

    // The camera comes back through a matrix and its inverse: a pixel centre on an edge may change sides.
    const app::Rgb8Image want = render(original), got = render(loaded);
    ASSERT_EQ(want.rgb.size(), got.rgb.size());
    int differing = 0, worst = 0;
    for (std::size_t i = 0; i < want.rgb.size(); i += 3) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{want.rgb[i + c]} - int{got.rgb[i + c]}));
        differing += d > 1;
        worst = std::max(worst, d);
    }
    EXPECT_LE(differing, static_cast<int>(want.rgb.size() / 3 / 1000)) << "worst " << worst;
}

TEST(GltfExport, TheShippedAssetIsWhatTheWriterMakes) {
    const fs::path shipped = fs::path(RENDU_ASSET_DIR) / "models" / "default_scene.glb";
    ASSERT_TRUE(fs::exists(shipped)) << shipped << ": make it with rendu --export-gltf " << shipped.string();
    EXPECT_TRUE(read_bytes(shipped) == export_default(true).bytes)
        << shipped << " is stale: remake it with rendu --export-gltf " << shipped.string();
}

TEST(GltfExport, JsonFlavourLoadsToo) {
    const fs::path path = fs::path(RENDU_TEST_OUTPUT_DIR) / "default_scene_roundtrip.gltf";
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << export_default(false).bytes;
    const app::Model model = app::load_model(path);
    std::size_t triangles = 0;
    for (const app::Mesh& m : model.meshes) triangles += m.triangles.size();
    EXPECT_EQ(triangles, 15308u);
}

}  // namespace
