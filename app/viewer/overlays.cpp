#include "app/viewer/overlays.h"

#include "app/render/trace_3d.h"
#include "app/scene/camera.h"
#include "app/viewer/imgui_glm.h"
#include "app/viewer/models/camera_control.h"
#include "app/viewer/models/scanline_steps.h"
#include "raster/triangle_scanline.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <glm/trigonometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace app::viewer {
namespace {


}  // namespace

void depth_probe(const raster::Framebuffer& frame, const FramePlacement& placement, const CameraSettings& camera, DepthMode depth,
                 const glm::ivec2& pixel, bool view_distance) {
    if (!frame.color.contains(pixel.x, pixel.y) || !frame.depth.contains(pixel.x, pixel.y)) return;
    (void)placement;
    const raster::Rgba8 c = frame.color(pixel.x, pixel.y);
    const float d = frame.depth(pixel.x, pixel.y);
    ImGui::BeginTooltip();
    ImGui::Text("pixel (%d, %d)  rgb %u %u %u", pixel.x, pixel.y, unsigned{c.r}, unsigned{c.g}, unsigned{c.b});
    if (is_cleared_depth(d, depth)) {
        ImGui::Text("depth %g (cleared: nothing drawn here)", static_cast<double>(d));
    } else {
        if (depth == DepthMode::Reversed) ImGui::Text("stored %.9g  reversed depth %.9g", static_cast<double>(d), -static_cast<double>(d));
        else ImGui::Text("depth %.6f  NDC z %.6f", static_cast<double>(d), static_cast<double>(ndc_z_from_depth(d)));
        if (view_distance)
            ImGui::Text("view distance %.4f  (near %.3g, far %.3g)", static_cast<double>(app::view_distance_from_depth(d, camera, depth)),
                        static_cast<double>(camera.near_plane), static_cast<double>(camera.far_plane));
    }
    ImGui::EndTooltip();
}

void scanline_overlay(const PickedTriangle& triangle, const FramePlacement& placement, const glm::ivec2& pixel) {
    const auto& p = triangle.p;
    // Colour and window depth ride together through the table: the overlay shows both at each span's ends.
    using Row = raster::ScanlineRow<glm::vec4>;
    auto value = [&](std::size_t k) { return glm::vec4(triangle.c[k], triangle.has_depth ? triangle.depth[k] : 0.0f); };
    const raster::TriangleScanline<glm::vec4> table(p[0], p[1], p[2], value(0), value(1), value(2), 0, placement.frame.y - 1);
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const float cell = placement.pixel_size();
    const Row* hovered = nullptr;
    for (const Row& row : table) {
        const glm::vec2 a = placement.to_window({static_cast<float>(row.left.coordinate.x), static_cast<float>(row.y)});
        const glm::vec2 b = placement.to_window({static_cast<float>(row.right.coordinate.x) + 1.0f, static_cast<float>(row.y) + 1.0f});
        const bool is_hovered = row.y == pixel.y;
        if (is_hovered) hovered = &row;
        // Every other row a little darker, so that neighbouring spans stay apart when pixels are small.
        const ImU32 bar = is_hovered ? IM_COL32(255, 255, 0, 150) : (row.y % 2 ? IM_COL32(0, 0, 0, 70) : IM_COL32(255, 255, 255, 70));
        draw->AddRectFilled(im(a), im(b), bar);
        if (cell >= 3.0f) {
            draw->AddRect(im(a), im(a + glm::vec2(cell)), IM_COL32(255, 0, 255, 255));
            draw->AddRect(im(b - glm::vec2(cell)), im(b), IM_COL32(0, 255, 255, 255));
        }
    }
    for (int e = 0; e < 3; ++e) {
        const glm::vec2 a = placement.to_window(glm::vec2(p[e]) + 0.5f), b = placement.to_window(glm::vec2(p[(e + 1) % 3]) + 0.5f);
        draw->AddLine(im(a), im(b), IM_COL32(255, 255, 255, 200), 1.0f);
    }
    ImGui::BeginTooltip();
    ImGui::Text("%s: (%d, %d) (%d, %d) (%d, %d), %zu rows", triangle.label.c_str(), p[0].x, p[0].y, p[1].x, p[1].y, p[2].x, p[2].y,
                table.size());
    if (triangle.has_depth) ImGui::TextDisabled("vertices truncated to pixels, as the scanline rasterizer does");
    if (hovered) {
        const glm::vec4& l = hovered->left.parameter;
        const glm::vec4& r = hovered->right.parameter;
        ImGui::Text("row y = %d: left x = %d, right x = %d (%d pixels)", hovered->y, hovered->left.coordinate.x,
                    hovered->right.coordinate.x, hovered->right.coordinate.x - hovered->left.coordinate.x + 1);
        ImGui::ColorButton("##left", ImVec4(l.r, l.g, l.b, 1.0f));
        ImGui::SameLine();
        ImGui::Text("left (%.3f, %.3f, %.3f)", static_cast<double>(l.r), static_cast<double>(l.g), static_cast<double>(l.b));
        if (triangle.has_depth) {
            ImGui::SameLine();
            ImGui::Text("depth %.5f", static_cast<double>(l.a));
        }
        ImGui::ColorButton("##right", ImVec4(r.r, r.g, r.b, 1.0f));
        ImGui::SameLine();
        ImGui::Text("right (%.3f, %.3f, %.3f)", static_cast<double>(r.r), static_cast<double>(r.g), static_cast<double>(r.b));
        if (triangle.has_depth) {
            ImGui::SameLine();
            ImGui::Text("depth %.5f", static_cast<double>(r.a));
        }
    }
    ImGui::TextDisabled("T: open it in the scanline step view");
    ImGui::EndTooltip();
}

void triangle_pipeline_window(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings,
                              const glm::ivec2& frame_size, const PickedTriangle& triangle) {
    if (!triangle.has_depth || triangle.mesh >= scene.model.meshes.size() ||
        triangle.triangle >= scene.model.meshes[triangle.mesh].triangles.size())
        return;
    std::ostringstream text;
    print_triangle(text, trace_triangle(scene, camera, settings, frame_size, triangle.mesh, triangle.triangle), settings.shading);
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + viewport->WorkSize.x - 10.0f, viewport->WorkPos.y + 40.0f), ImGuiCond_Always,
                            ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    constexpr ImGuiWindowFlags kFlags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                        ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings;
    if (ImGui::Begin("Triangle under the cursor (as --trace prints it)", nullptr, kFlags)) ImGui::TextUnformatted(text.str().c_str());
    ImGui::End();
}

void axes_overlay(const CameraSettings& camera, const glm::vec2& centre, float length) {
    // The view's right and up vectors; a world axis shows as its components along them (screen y points down).
    glm::vec3 to_eye, right, up;
    if (camera.look_at_eye && glm::length(*camera.look_at_eye - camera.target) > 0.0f) {
        to_eye = glm::normalize(*camera.look_at_eye - camera.target);
        right = glm::cross(camera.up, to_eye);
        right = glm::length(right) > 0.0f ? glm::normalize(right) : glm::vec3(1.0f, 0.0f, 0.0f);
        up = glm::cross(to_eye, right);
    } else {
        const float az = glm::radians(camera.azimuth_deg), el = glm::radians(camera.elevation_deg);
        to_eye = {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
        right = {std::cos(az), 0.0f, -std::sin(az)};
        up = glm::cross(to_eye, right);
    }
    struct Axis {
        glm::vec3 direction;
        ImU32 color;
        const char* name;
    };
    std::array<Axis, 3> axes = {{{{1, 0, 0}, IM_COL32(230, 60, 60, 255), "X"},
                                 {{0, 1, 0}, IM_COL32(60, 200, 60, 255), "Y"},
                                 {{0, 0, 1}, IM_COL32(70, 110, 255, 255), "Z"}}};
    // Farthest first, so that the axis pointing at the viewer is drawn on top.
    std::sort(axes.begin(), axes.end(),
              [&](const Axis& a, const Axis& b) { return glm::dot(a.direction, to_eye) < glm::dot(b.direction, to_eye); });
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    draw->AddCircleFilled(im(centre), length * 1.25f, IM_COL32(0, 0, 0, 90));
    for (const Axis& axis : axes) {
        const glm::vec2 tip = centre + length * glm::vec2(glm::dot(axis.direction, right), -glm::dot(axis.direction, up));
        draw->AddLine(im(centre), im(tip), axis.color, 2.0f);
        draw->AddText(im(tip + glm::vec2(-3.0f, -7.0f)), axis.color, axis.name);
    }
}

}  // namespace app::viewer
