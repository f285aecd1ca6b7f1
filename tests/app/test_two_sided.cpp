// Double-sided materials (glTF doubleSided): a back face is drawn and lit with its normal reversed, in every shading;
// a one-sided back face, with culling off, keeps its normal as OpenGL does.
#include "app/io/image_io.h"
#include "app/render/renderer.h"
#include "app/scene/mesh_transform.h"
#include "app/scene/procedural_meshes.h"

#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

namespace {

// A quad facing +Z, seen from behind (the eye on -Z) by the headlight, half grey.
app::Scene quad_seen_from_behind(bool double_sided, app::Shading shading) {
    app::Scene scene;
    scene.width = scene.height = 33;
    app::Mesh plane = app::make_plane(2.0f);
    app::apply_rotation(plane, {1, 0, 0}, glm::radians(90.0f));
    app::Material material;
    material.base_color = raster::Color(0.5f);
    material.double_sided = double_sided;
    scene.model.materials.push_back(material);
    plane.material = 0;
    scene.model.meshes.push_back(std::move(plane));
    scene.camera.azimuth_deg = 180.0f;
    scene.camera.distance = 2.0f;
    scene.settings.shading = shading;
    scene.settings.cull_back = false;
    return scene;
}

int centre_red(const app::Scene& scene) {
    raster::Framebuffer frame;
    app::render_frame(scene, scene.camera, scene.settings, frame);
    return frame.color(16, 16).r;
}

TEST(TwoSided, ABackFaceIsLitWithItsNormalReversed) {
    // Per fragment at the centre, facing the headlight: (Ka + Kd) 0.5 + Ks = 1.1, clamped to 255.
    EXPECT_EQ(centre_red(quad_seen_from_behind(true, app::Shading::Phong)), 255);
    EXPECT_EQ(centre_red(quad_seen_from_behind(true, app::Shading::Blinn)), 255);
    // Flat lights each triangle at its centroid, Gouraud at the corners: less than full, far above the ambient term.
    EXPECT_GT(centre_red(quad_seen_from_behind(true, app::Shading::Flat)), 100);
    EXPECT_GT(centre_red(quad_seen_from_behind(true, app::Shading::Gouraud)), 100);
    // One-sided, culling off: the normal points away, so the diffuse term is 0 and the ambient term 0.2 x 0.5 is left;
    // but the handout's Phong specular is not gated by the diffuse term, and the light mirrored about the reversed
    // normal comes straight back to the eye: 0.1 + 0.6 (as OpenGL draws the same formula; Blinn's <n, h> is 0).
    EXPECT_EQ(centre_red(quad_seen_from_behind(false, app::Shading::Flat)), 26);
    EXPECT_EQ(centre_red(quad_seen_from_behind(false, app::Shading::Gouraud)), 26);
    EXPECT_EQ(centre_red(quad_seen_from_behind(false, app::Shading::Blinn)), 26);
    EXPECT_EQ(centre_red(quad_seen_from_behind(false, app::Shading::Phong)), 179);
}

}  // namespace
