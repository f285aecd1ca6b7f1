// The scenes `rendu report` measures when it is given none, made in code so that the report needs no file: each one is
// a case where some cheaper way to draw goes wrong in its own way (docs/report.md, "Scenes").
#pragma once

#include "app/scene/scene.h"

#include <string>
#include <vector>

namespace app {

struct ReportScene {
    std::string name;         // file-name safe: the CSV's scene column and the heat maps' prefix
    std::string description;  // one line for report.md
    Scene scene;
};

// A plane to the horizon under a 16 x 16 checker that repeats every 4 units (each cell 0.25 units), its material's filter
// bilinear: minification far away is where the texture filters part.
Scene checker_horizon_scene();
// A Siemens star (wedges narrowing to nothing at its centre) turned away at a grazing angle, and a fence of thin posts
// and wires receding from the camera: edges everywhere and features below a pixel, the worst case for aliasing.
Scene thin_features_scene();
// The handout's figure 5 (assets/scenes/handout_6_sphere_sum.json): the orange sphere, a view-space light up and to the
// left, ambient + diffuse + specular.
Scene phong_sphere_scene();
// A torus with ridges of two frequencies, 345,600 triangles, most of them smaller than a pixel at the report's size.
Scene dense_torus_scene();

// The built-in scene and the four above, in that order.
std::vector<ReportScene> builtin_report_scenes();

}  // namespace app
