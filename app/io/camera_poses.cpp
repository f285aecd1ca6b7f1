#include "app/io/camera_poses.h"

#include "app/scene/camera.h"
#include "app/scene/error.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace app {
namespace {

// The numbers of a list separated by commas or spaces, or nullopt at the first token that is not a number.
std::optional<std::vector<float>> numbers_of(const std::string& text) {
    std::string spaced = text;
    for (char& c : spaced) if (c == ',') c = ' ';
    std::istringstream in(spaced);
    std::vector<float> numbers;
    std::string token;
    while (in >> token) {
        std::size_t used = 0;
        float v = 0.0f;
        try {
            v = std::stof(token, &used);
        } catch (const std::exception&) {
            return std::nullopt;
        }
        if (used != token.size() || !std::isfinite(v)) return std::nullopt;
        numbers.push_back(v);
    }
    return numbers;
}

}  // namespace

std::string pose_from_numbers(const std::vector<float>& n, glm::mat4& pose) {
    if (n.size() != 16 && n.size() != 12)
        return std::to_string(n.size()) + " numbers: a pose is 16 (a 4x4 camera-to-world matrix, row by row) or 12 (its top three rows)";
    pose = glm::mat4(1.0f);
    for (int row = 0; row < static_cast<int>(n.size()) / 4; ++row)
        for (int col = 0; col < 4; ++col) pose[col][row] = n[static_cast<std::size_t>(4 * row + col)];
    const std::string problem = pose_problem(pose);
    return problem.empty() ? problem : "not a rigid camera-to-world transform: " + problem;
}

Intrinsics parse_intrinsics(const std::string& text, const std::string& option) {
    const auto n = numbers_of(text);
    if (!n || n->size() != 4) throw UsageError(option + ": expected FX,FY,CX,CY in pixels, e.g. 500,500,319.5,239.5, got '" + text + "'");
    if (!((*n)[0] > 0.0f) || !((*n)[1] > 0.0f)) throw UsageError(option + ": the focal lengths FX and FY must be positive, got '" + text + "'");
    return {(*n)[0], (*n)[1], (*n)[2], (*n)[3]};
}

glm::mat4 parse_pose(const std::string& text, const std::string& where) {
    const auto n = numbers_of(text);
    if (!n) throw UsageError(where + ": expected 16 numbers (a 4x4 camera-to-world matrix, row by row) or a file of poses, got '" + text + "'");
    glm::mat4 pose;
    if (const std::string why = pose_from_numbers(*n, pose); !why.empty()) throw UsageError(where + ": " + why);
    return pose;
}

std::vector<glm::mat4> read_poses(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path.string() + ": cannot read the pose file");
    std::vector<glm::mat4> poses;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        const auto n = numbers_of(line);
        const std::string where = path.string() + ":" + std::to_string(number) + ": ";
        if (!n) throw InputError(where + "expected the numbers of a pose, separated by spaces or commas");
        if (n->empty()) continue;
        glm::mat4 pose;
        if (const std::string why = pose_from_numbers(*n, pose); !why.empty()) throw InputError(where + why);
        poses.push_back(pose);
    }
    if (poses.empty()) throw InputError(path.string() + ": holds no pose");
    return poses;
}

}  // namespace app
