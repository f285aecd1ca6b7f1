#include "app/viewer/models/handout_scenes.h"

#include <array>
#include <system_error>

namespace app::viewer {

namespace {

constexpr std::array kHandoutScenes = {
    HandoutScene{"§2 The environment", "the skeleton's main(): a 40 x 25 image", "skeleton_main.json", false},
    HandoutScene{"§2 The environment", "a column from black to white", "gradient_column.json", false},
    HandoutScene{"§3 Lines", "bresenham({5,5}, {12,9}): eight pixels", "line_handout.json", false},
    HandoutScene{"§3 Lines", "the eight octants, both ways, colours interpolated", "lines_octants.json", false},
    HandoutScene{"§3 Lines", "a one-pixel line (p0 = p1)", "line_one_pixel.json", false},
    HandoutScene{"§4 Triangles", "three edges in one colour", "wireframe.json", false},
    HandoutScene{"§4 Triangles", "the scanline table of the values 0, 1, 2", "scanline_values.json", false},
    HandoutScene{"§4 Triangles", "a triangle in one colour", "triangle_uniform.json", false},
    HandoutScene{"§4 Triangles", "a triangle in red, green and blue", "triangle_colors.json", false},
    HandoutScene{"§5 Depth", "points and lines against the z-buffer", "depth_lines_points.json", false},
    HandoutScene{"§5 Depth", "figure 4: triangles through one another", "depth_triangles.json", false},
    HandoutScene{"§6 Projection", "the projected triangle (60°, near 0.1, far 20)", "handout_6_projected_triangle.json", false},
    HandoutScene{"§6 Projection", "the lit triangle, Phong per vertex", "handout_6_lit_triangle_per_vertex.json", false},
    HandoutScene{"§6 Projection", "the lit triangle, facing the eye", "handout_6_lit_triangle_facing.json", false},
    HandoutScene{"§6 Projection", "the lit triangle, tilted 45°", "handout_6_lit_triangle_tilt45.json", false},
    HandoutScene{"§6 Projection", "the lit triangle, tilted 80°", "handout_6_lit_triangle_tilt80.json", false},
    HandoutScene{"§6 Projection", "figure 5: the sphere's ambient term", "handout_6_sphere_ambient.json", false},
    HandoutScene{"§6 Projection", "figure 5: the sphere's diffuse term", "handout_6_sphere_diffuse.json", false},
    HandoutScene{"§6 Projection", "figure 5: the sphere's specular term", "handout_6_sphere_specular.json", false},
    HandoutScene{"§6 Projection", "figure 5: the sum of the three", "handout_6_sphere_sum.json", false},
    HandoutScene{"§7 Meshes", "figure 6: the dino, white", "handout_dino_white.json", true},
    HandoutScene{"§7 Meshes", "figure 7: the dino, textured", "handout_dino.json", true},
    HandoutScene{"§7 Meshes", "the textured plane", "handout_plane.json", true},
    HandoutScene{"§7 Meshes", "the dino on the plane", "handout_dino_on_plane.json", true},
    HandoutScene{"§7 Meshes", "the monkey head", "handout_monkey.json", true},
    HandoutScene{"§7 Meshes", "a checker texture, made in the scene", "textured_checker.json", false},
};

std::optional<std::filesystem::path> existing_dir(const std::filesystem::path& dir) {
    std::error_code error;
    if (std::filesystem::is_directory(dir, error)) return dir;
    return std::nullopt;
}

}  // namespace

std::span<const HandoutScene> handout_scenes() { return kHandoutScenes; }

std::optional<std::filesystem::path> asset_scenes_dir() {
    std::error_code error;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error)
        if (auto installed = existing_dir(exe.parent_path().parent_path() / "share/rendu/assets/scenes")) return installed;
    return existing_dir(RENDU_SOURCE_ASSET_SCENES);
}

std::string missing_handout_data_message(const std::string& error) {
    return error + "\nThe handout's own files (dino.obj, dino.ppm, plane.obj, ...) come with the handout, not with rendu: "
                   "start rendu with --data DIR, or RENDU_DATA=DIR, naming their folder.";
}

}  // namespace app::viewer
