#include "app/scene/default_scene.h"

#include "app/scene/mesh_transform.h"
#include "app/scene/procedural_meshes.h"

#include <glm/trigonometric.hpp>

namespace app {

// Procedural meshes only, so that it needs no file: a sphere inside a tilted torus, a cube beside them, on a plane.
Scene default_scene() {
    Scene s;
    s.name = "built-in";
    s.width = 960;
    s.height = 540;
    s.background = {0.08f, 0.09f, 0.11f};

    Mesh sphere = make_uv_sphere(48, 96, 0.55f);
    fill_color(sphere, {0.85f, 0.25f, 0.2f});
    Mesh torus = make_torus(0.95f, 0.16f, 96, 32);
    apply_rotation(torus, {1.0f, 0.0f, 0.0f}, glm::radians(70.0f));
    apply_rotation(torus, {0.0f, 1.0f, 0.0f}, glm::radians(-25.0f));
    fill_color(torus, {0.95f, 0.75f, 0.25f});
    Mesh cube = make_cube(0.6f);
    apply_rotation(cube, {0.0f, 1.0f, 0.0f}, glm::radians(30.0f));
    apply_translation(cube, {1.75f, -0.7f, -0.3f});
    fill_color(cube, {0.25f, 0.55f, 0.9f});
    Mesh floor = make_plane(6.0f, 8);
    apply_translation(floor, {0.0f, -1.0f, 0.0f});
    fill_color(floor, {0.6f, 0.62f, 0.65f});
    for (Mesh* m : {&sphere, &torus, &cube, &floor}) s.model.meshes.push_back(std::move(*m));

    s.camera.azimuth_deg = 20.0f;
    s.camera.elevation_deg = 18.0f;
    s.camera.distance = 4.6f;
    s.settings.shading = Shading::Phong;
    s.settings.light.headlight = false;
    s.settings.light.view_space = false;
    s.settings.light.position = {3.0f, 4.0f, 5.0f};
    return s;
}

}  // namespace app
