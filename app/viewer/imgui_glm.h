// GLM's vectors as Dear ImGui's, for the panels and overlays that draw with both.
#pragma once

#include <glm/vec2.hpp>
#include <imgui.h>

namespace app::viewer {

inline ImVec2 im(const glm::vec2& v) { return {v.x, v.y}; }

}  // namespace app::viewer
