// Cameras as calibrated cameras and datasets give them: pinhole intrinsics "fx,fy,cx,cy" in pixels, and camera-to-world
// poses, one 4x4 matrix (16 numbers, row by row, or 12: its top three rows) or a file of one pose a line, for a
// trajectory. The axes are OpenCV's (docs/scene.md, "Calibrated cameras").
#pragma once

#include "app/scene/render_settings.h"

#include <glm/mat4x4.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace app {

// Throws UsageError naming `option`: four numbers, the focal lengths positive.
Intrinsics parse_intrinsics(const std::string& text, const std::string& option);
// The pose of 16 or 12 numbers, row by row, into `pose`; or why they are none (a count, or pose_problem's reason).
std::string pose_from_numbers(const std::vector<float>& numbers, glm::mat4& pose);
// One pose from the text of its numbers; throws UsageError naming `where` for a count other than 16 or 12, or a pose that is not
// rigid (pose_problem).
glm::mat4 parse_pose(const std::string& text, const std::string& where);
// The poses of a file, one a line ('#' comments and blank lines skipped). Throws InputError naming the file and line.
std::vector<glm::mat4> read_poses(const std::filesystem::path& path);

}  // namespace app
