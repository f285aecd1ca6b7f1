// [SECTION] player, grid drawing, Bresenham window, scanline window
#include "app/viewer/step_windows.h"

#include "app/viewer/imgui_glm.h"
#include "app/viewer/models/step_window_places.h"

#include <glm/common.hpp>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

namespace app::viewer {
namespace {

ImU32 to_u32(const raster::Color& c, float alpha = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha)); }
double d(float v) { return static_cast<double>(v); }

constexpr float kFirstFreeColumn = 456.0f;  // right of the settings panel (viewer.cpp: 8 + 440 + 8)

constexpr ImU32 kCurrent = IM_COL32(255, 220, 0, 255);
constexpr ImU32 kLeftEnd = IM_COL32(255, 60, 255, 255);
constexpr ImU32 kRightEnd = IM_COL32(0, 230, 255, 255);
constexpr ImU32 kWrong = IM_COL32(255, 70, 70, 255);
constexpr ImU32 kMissing = IM_COL32(255, 150, 20, 255);

// [SECTION] grid drawing

// A zoomed pixel grid on the window's draw list: cells of `cell` screen pixels for the pixel rectangle that starts at
// `first` and spans `extent` pixels. The invisible button over it takes the clicks.
class PixelGrid {
public:
    PixelGrid(const char* id, const glm::ivec2& first, const glm::ivec2& extent, float cell)
        : first_(first), extent_(extent), cell_(cell) {
        const ImVec2 corner = ImGui::GetCursorScreenPos();
        origin_ = {corner.x, corner.y};
        const glm::vec2 size = glm::vec2(extent) * cell;
        ImGui::InvisibleButton(id, im(glm::max(size, glm::vec2(1.0f))), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
        hovered_ = ImGui::IsItemHovered();
        draw_ = ImGui::GetWindowDrawList();
        draw_->AddRectFilled(im(origin_), im(origin_ + size), IM_COL32(24, 24, 28, 255));
        if (cell >= 4.0f) {
            for (int x = 0; x <= extent.x; ++x)
                draw_->AddLine(im(origin_ + glm::vec2(static_cast<float>(x) * cell, 0.0f)),
                               im(origin_ + glm::vec2(static_cast<float>(x) * cell, size.y)), IM_COL32(60, 60, 66, 255));
            for (int y = 0; y <= extent.y; ++y)
                draw_->AddLine(im(origin_ + glm::vec2(0.0f, static_cast<float>(y) * cell)),
                               im(origin_ + glm::vec2(size.x, static_cast<float>(y) * cell)), IM_COL32(60, 60, 66, 255));
        }
    }

    // The pixel under the mouse, if the mouse is over the grid.
    std::optional<glm::ivec2> hovered_pixel() const {
        if (!hovered_) return std::nullopt;
        const ImVec2 m = ImGui::GetIO().MousePos;
        const glm::vec2 local = (glm::vec2(m.x, m.y) - origin_) / cell_;
        const glm::ivec2 p = first_ + glm::ivec2(glm::floor(local));
        return p;
    }
    bool clicked(ImGuiMouseButton button) const { return hovered_ && ImGui::IsMouseClicked(button); }

    glm::vec2 corner(const glm::ivec2& p) const { return origin_ + glm::vec2(p - first_) * cell_; }
    glm::vec2 centre(const glm::ivec2& p) const { return corner(p) + glm::vec2(0.5f * cell_); }
    bool contains(const glm::ivec2& p) const {
        return p.x >= first_.x && p.y >= first_.y && p.x < first_.x + extent_.x && p.y < first_.y + extent_.y;
    }
    void fill(const glm::ivec2& p, ImU32 color, float inset = 0.0f) const {
        if (contains(p)) draw_->AddRectFilled(im(corner(p) + glm::vec2(inset)), im(corner(p) + glm::vec2(cell_ - inset)), color);
    }
    void outline(const glm::ivec2& p, ImU32 color, float thickness = 1.0f) const {
        if (contains(p)) draw_->AddRect(im(corner(p) + glm::vec2(0.5f)), im(corner(p) + glm::vec2(cell_ - 0.5f)), color, 0.0f, 0, thickness);
    }
    void segment(const glm::vec2& a, const glm::vec2& b, ImU32 color) const {
        // From pixel centre to pixel centre, in pixel units.
        draw_->AddLine(im(origin_ + (a - glm::vec2(first_) + 0.5f) * cell_), im(origin_ + (b - glm::vec2(first_) + 0.5f) * cell_), color,
                       1.5f);
    }
    void label(const glm::ivec2& p, const char* text, ImU32 color) const {
        if (contains(p)) draw_->AddText(im(corner(p) + glm::vec2(cell_ + 2.0f, -2.0f)), color, text);
    }
    float cell() const { return cell_; }

private:
    glm::ivec2 first_, extent_;
    float cell_;
    glm::vec2 origin_{0.0f};
    bool hovered_ = false;
    ImDrawList* draw_ = nullptr;
};

// Its own first place (step_window_places.h), and an opaque background: the frame behind must not show through the
// grid, whose dark cells are the pixels not drawn.
void place_step_window(StepWindow which) {
    const ImVec2 viewport = ImGui::GetMainViewport()->Size;
    const WindowPlace place = step_window_place(which, {viewport.x, viewport.y}, kFirstFreeColumn);
    ImGui::SetNextWindowPos(im(place.position), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(im(place.size), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(1.0f);
}

// The largest cell size (screen pixels per grid pixel) that fits `extent` into `room`, within [lo, hi].
float cell_size(const glm::ivec2& extent, const glm::vec2& room, float lo, float hi) {
    const float fit = std::min(room.x / static_cast<float>(std::max(extent.x, 1)), room.y / static_cast<float>(std::max(extent.y, 1)));
    return std::clamp(std::floor(fit), lo, hi);
}

void color_swatch(const char* id, const raster::Color& c) {
    ImGui::ColorButton(id, ImVec4(c.r, c.g, c.b, 1.0f), ImGuiColorEditFlags_NoTooltip, ImVec2(12.0f, 12.0f));
}

}  // namespace

// [SECTION] player

void StepPlayer::advance(float seconds, int count) {
    done = std::clamp(done, 0, count);
    if (!playing) return;
    clock += seconds * steps_per_second;
    const int whole = static_cast<int>(clock);
    clock -= static_cast<float>(whole);
    done = std::min(done + whole, count);
    if (done == count) playing = false;
}

bool StepPlayer::controls(int count) {
    const int before = done;
    if (ImGui::Button("|<")) done = 0;
    ImGui::SameLine();
    ImGui::PushButtonRepeat(true);
    if (ImGui::Button("<")) done = std::max(0, done - 1);
    ImGui::SameLine();
    if (ImGui::Button(">")) done = std::min(count, done + 1);
    ImGui::PopButtonRepeat();
    ImGui::SameLine();
    if (ImGui::Button(">|")) done = count;
    ImGui::SameLine();
    if (ImGui::Button(playing ? "pause" : "play")) {
        if (!playing && done == count) done = 0;
        playing = !playing;
        clock = 0.0f;
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120.0f);
    ImGui::SliderFloat("steps/s", &steps_per_second, 0.5f, 200.0f, "%.1f", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::SliderInt("##step", &done, 0, count, "step %d", ImGuiSliderFlags_AlwaysClamp);
    return done != before;
}

// [SECTION] Bresenham window

void bresenham_step_window(bool& open, BresenhamStepView& view, float seconds) {
    if (!open) return;
    place_step_window(StepWindow::Bresenham);
    if (!ImGui::Begin("Bresenham step by step", &open)) {
        ImGui::End();
        return;
    }
    bool edited = false;
    const glm::ivec2 last = view.grid - 1;
    ImGui::SetNextItemWidth(120.0f);
    edited |= ImGui::InputInt2("p0", &view.p0.x);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120.0f);
    edited |= ImGui::InputInt2("p1", &view.p1.x);
    ImGui::SameLine();
    ImGui::TextDisabled("left click: p0, right click: p1");
    view.p0 = glm::clamp(view.p0, glm::ivec2(0), last);
    view.p1 = glm::clamp(view.p1, glm::ivec2(0), last);
    if (ImGui::Checkbox("no symmetry: the raw first-octant loop (question 13)", &view.no_symmetry)) edited = true;
    if (edited || !view.traced) {
        view.trace = trace_bresenham(view.p0, view.p1);
        view.raw = trace_without_symmetry(view.p0, view.p1);
        view.traced = true;
        view.player.done = 0;
    }
    const BresenhamTrace& t = view.trace;
    const std::vector<BresenhamStep>& steps = view.no_symmetry ? view.raw.steps : t.steps;
    const int count = static_cast<int>(steps.size());
    view.player.advance(seconds, count);
    view.player.controls(count);
    ImGui::SameLine();
    ImGui::Checkbox("outline the pixels to come", &view.show_remaining);

    // Left: the real line on the image grid. Right: its first-octant image, the loop's own coordinates.
    const float room_y = std::max(120.0f, ImGui::GetContentRegionAvail().y - 190.0f);
    const float cell = cell_size(view.grid, {ImGui::GetContentRegionAvail().x * 0.62f, room_y}, 4.0f, 24.0f);
    const int done = view.player.done;
    ImGui::BeginGroup();
    ImGui::Text("the line, octant %d", t.octant);
    const PixelGrid grid("##line grid", {0, 0}, view.grid, cell);
    grid.segment(t.p0, t.p1, IM_COL32(255, 255, 255, 90));
    for (int k = 0; k < count; ++k) {
        const glm::ivec2& p = steps[static_cast<std::size_t>(k)].pixel;
        if (k < done) grid.fill(p, IM_COL32(230, 230, 240, 255), 1.0f);
        else if (view.show_remaining) grid.outline(p, IM_COL32(120, 120, 140, 255));
    }
    if (view.no_symmetry && done == count) {
        for (const glm::ivec2& p : view.raw.wrong) grid.outline(p, kWrong, 2.0f);
        for (const glm::ivec2& p : view.raw.missing) grid.outline(p, kMissing, 2.0f);
    }
    if (done > 0) grid.outline(steps[static_cast<std::size_t>(done - 1)].pixel, kCurrent, 2.0f);
    grid.label(t.p0, "p0", IM_COL32(255, 140, 140, 255));
    grid.label(t.p1, "p1", IM_COL32(140, 200, 255, 255));
    if (const auto hovered = grid.hovered_pixel()) {
        ImGui::SetTooltip("(%d, %d)", hovered->x, hovered->y);
        if (grid.clicked(ImGuiMouseButton_Left)) view.p0 = *hovered;
        if (grid.clicked(ImGuiMouseButton_Right)) view.p1 = *hovered;
        if (view.p0 != t.p0 || view.p1 != t.p1) view.traced = false;
    }
    ImGui::EndGroup();
    ImGui::SameLine();
    ImGui::BeginGroup();
    if (view.no_symmetry) {
        const RawFirstOctantTrace& raw = view.raw;
        ImGui::TextUnformatted("without the symmetry");
        ImGui::TextWrapped("The loop runs x from %d to %d and steps y up by at most one per x, whatever the octant.", t.p0.x, t.p1.x);
        if (raw.steps.empty()) ImGui::TextWrapped("p1 is left of p0: x never reaches it, nothing is drawn.");
        else if (raw.steps.back().pixel != t.p1)
            ImGui::TextWrapped("It ends at (%d, %d), not at p1.", raw.steps.back().pixel.x, raw.steps.back().pixel.y);
        ImGui::TextColored(ImVec4(1.0f, 0.3f, 0.3f, 1.0f), "%zu pixels not on the line", raw.wrong.size());
        ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.1f, 1.0f), "%zu pixels of the line missing", raw.missing.size());
        if (raw.wrong.empty() && raw.missing.empty()) ImGui::TextWrapped("First octant: the raw loop is right here.");
        ImGui::TextDisabled("(marked once every step is played)");
        ImGui::EndGroup();
    } else {
        ImGui::TextUnformatted("first-octant image");
        const glm::ivec2 extent{t.dx + 1, t.dy + 1};
        const float octant_cell = cell_size(extent, {ImGui::GetContentRegionAvail().x, room_y}, 2.0f, 24.0f);
        const PixelGrid image("##octant grid", t.p0_first_octant, extent, octant_cell);
        image.segment(t.p0_first_octant, t.p1_first_octant, IM_COL32(255, 255, 255, 90));
        for (int k = 0; k < count; ++k) {
            const glm::ivec2& p = t.steps[static_cast<std::size_t>(k)].first_octant;
            if (k < done) image.fill(p, IM_COL32(200, 230, 200, 255), 1.0f);
            else if (view.show_remaining) image.outline(p, IM_COL32(110, 130, 110, 255));
        }
        if (done > 0) image.outline(t.steps[static_cast<std::size_t>(done - 1)].first_octant, kCurrent, 2.0f);
        ImGui::Text("symmetry %s", symmetry_text(t.octant).c_str());
        ImGui::Text("inverse  %s", inverse_symmetry_text(t.octant).c_str());
        ImGui::EndGroup();
    }

    // What this step did, in the loop's words.
    ImGui::Separator();
    if (view.no_symmetry)
        ImGui::Text("p0 (%d, %d) -> p1 (%d, %d) as given: dx = %d, dy = %d, m = 2 dy = %d, e = -dx = %d", t.p0.x, t.p0.y, t.p1.x, t.p1.y,
                    t.p1.x - t.p0.x, t.p1.y - t.p0.y, 2 * (t.p1.y - t.p0.y), t.p0.x - t.p1.x);
    else
        ImGui::Text("p0 (%d, %d) -> p1 (%d, %d): octant %d, in the first octant (%d, %d) -> (%d, %d); dx = %d, dy = %d, m = 2 dy = %d",
                    t.p0.x, t.p0.y, t.p1.x, t.p1.y, t.octant, t.p0_first_octant.x, t.p0_first_octant.y, t.p1_first_octant.x,
                    t.p1_first_octant.y, t.dx, t.dy, t.m);
    if (view.no_symmetry && done == 0) {
        ImGui::Text("start: e = %d, y = %d; the loop runs x from %d to %d (%d pixels)", t.p0.x - t.p1.x, t.p0.y, t.p0.x, t.p1.x, count);
    } else if (view.no_symmetry) {
        const BresenhamStep& s = steps[static_cast<std::size_t>(done - 1)];
        ImGui::Text("step %d/%d: emit (%d, %d), drawn as it is; e = %d; e + m = %d", done, count, s.pixel.x, s.pixel.y, s.e_before, s.e_plus_m);
    } else if (done == 0) {
        ImGui::Text("start: e = -dx = %d, y = %d; the loop runs x from %d to %d (%d pixels)", t.e_initial, t.p0_first_octant.y,
                    t.p0_first_octant.x, t.p1_first_octant.x, count);
    } else {
        const BresenhamStep& s = t.steps[static_cast<std::size_t>(done - 1)];
        ImGui::Text("step %d/%d: emit (%d, %d) -> pixel (%d, %d); e = %d; e + m = %d + %d = %d", done, count, s.first_octant.x,
                    s.first_octant.y, s.pixel.x, s.pixel.y, s.e_before, s.e_before, t.m, s.e_plus_m);
        if (s.y_steps)
            ImGui::Text("e + m = %d >= 0: y + 1, e = %d - 2 dx = %d - %d = %d", s.e_plus_m, s.e_plus_m, s.e_plus_m, 2 * t.dx, s.e_after);
        else
            ImGui::Text("e + m = %d < 0: y stays, e = %d", s.e_plus_m, s.e_after);
    }
    // Every step, the current one highlighted.
    constexpr ImGuiTableFlags kTable = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
    if (ImGui::BeginTable("##bresenham steps", 6, kTable, ImVec2(0.0f, std::max(80.0f, ImGui::GetContentRegionAvail().y)))) {
        ImGui::TableSetupScrollFreeze(0, 1);
        for (const char* name : {"step", "first octant (x, y)", "e", "e + m", "y + 1?", "pixel"}) ImGui::TableSetupColumn(name);
        ImGui::TableHeadersRow();
        for (int k = 0; k < count; ++k) {
            const BresenhamStep& s = steps[static_cast<std::size_t>(k)];
            ImGui::TableNextRow();
            if (k == done - 1) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, IM_COL32(110, 90, 0, 255));
            ImGui::TableNextColumn();
            ImGui::Text("%d", k + 1);
            ImGui::TableNextColumn();
            ImGui::Text("(%d, %d)", s.first_octant.x, s.first_octant.y);
            ImGui::TableNextColumn();
            ImGui::Text("%d", s.e_before);
            ImGui::TableNextColumn();
            ImGui::Text("%d", s.e_plus_m);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(s.y_steps ? "yes, e -= 2 dx" : "no");
            ImGui::TableNextColumn();
            ImGui::Text("(%d, %d)", s.pixel.x, s.pixel.y);
            if (k == done - 1 && view.player.playing) ImGui::SetScrollHereY();
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

// [SECTION] scanline window

void load_triangle(ScanlineStepView& view, const PickedTriangle& triangle) {
    view.p = triangle.p;
    view.c = triangle.c;
    view.numbers = triangle.values.has_value();
    if (triangle.values) view.values = *triangle.values;
    view.source = triangle.label;
    view.traced = false;
}

void scanline_step_window(bool& open, ScanlineStepView& view, float seconds) {
    if (!open) return;
    place_step_window(StepWindow::Scanline);
    if (!ImGui::Begin("Scanline step by step", &open)) {
        ImGui::End();
        return;
    }
    bool edited = false;
    for (int i = 0; i < 3; ++i) {
        ImGui::PushID(i);
        char name[8];
        std::snprintf(name, sizeof name, "p%d", i);
        ImGui::RadioButton("##pick", &view.selected_vertex, i);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(110.0f);
        edited |= ImGui::InputInt2(name, &view.p[static_cast<std::size_t>(i)].x);
        ImGui::SameLine();
        if (view.numbers) {
            ImGui::SetNextItemWidth(60.0f);
            edited |= ImGui::InputFloat("##value", &view.values[static_cast<std::size_t>(i)], 0.0f, 0.0f, "%g");
        } else {
            edited |= ImGui::ColorEdit3("##colour", &view.c[static_cast<std::size_t>(i)].r, ImGuiColorEditFlags_NoInputs);
        }
        if (i < 2) ImGui::SameLine(0.0f, 24.0f);
        ImGui::PopID();
    }
    edited |= ImGui::Checkbox("numbers instead of colours (typed values, e.g. the handout's 0, 1, 2)", &view.numbers);
    ImGui::TextDisabled("%s; click the grid to move the selected vertex", view.source.c_str());
    // Numbers are shown on the grid as greys from the smallest (black) to the largest (white).
    const float lo_value = std::min({view.values[0], view.values[1], view.values[2]});
    const float hi_value = std::max({view.values[0], view.values[1], view.values[2]});
    auto shown = [&](const raster::Color& v) {
        if (!view.numbers) return to_u32(v);
        const float grey = hi_value > lo_value ? (v.r - lo_value) / (hi_value - lo_value) : 1.0f;
        return to_u32(raster::Color(grey));
    };
    if (edited || !view.traced) {
        try {
            const std::array<raster::Color, 3> carried =
                view.numbers ? std::array<raster::Color, 3>{raster::Color(view.values[0]), raster::Color(view.values[1]), raster::Color(view.values[2])}
                             : view.c;
            view.trace = trace_scanline(view.p, carried);
            view.error.clear();
        } catch (const std::invalid_argument& e) {
            view.trace = {};
            view.error = e.what();
        }
        view.traced = true;
        view.player.done = 0;
    }
    if (!view.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", view.error.c_str());
    const ScanlineTrace& t = view.trace;
    const int edge_count = static_cast<int>(t.edge_steps.size());
    const int count = static_cast<int>(t.step_count());
    view.player.advance(seconds, count);
    view.player.controls(count);
    const int done = view.player.done;

    // The grid covers the triangle with a margin of two pixels.
    const glm::ivec2 lo = glm::min(glm::min(view.p[0], view.p[1]), view.p[2]) - 2;
    const glm::ivec2 hi = glm::max(glm::max(view.p[0], view.p[1]), view.p[2]) + 2;
    const glm::ivec2 extent = glm::max(hi - lo + 1, glm::ivec2(16, 12));
    const float room_y = std::max(120.0f, ImGui::GetContentRegionAvail().y - 120.0f);
    const float cell = cell_size(extent, {ImGui::GetContentRegionAvail().x * 0.6f, room_y}, 2.0f, 28.0f);
    ImGui::BeginGroup();
    const PixelGrid grid("##scanline grid", lo, extent, cell);
    const auto rows = rows_after(t, static_cast<std::size_t>(std::min(done, edge_count)));
    const int filled = std::max(0, done - edge_count);
    for (int i = 0; i < filled; ++i) {
        const ScanlineFillStep& s = t.fill_steps[static_cast<std::size_t>(i)];
        grid.fill(s.pixel, shown(s.value));
    }
    for (int i = 0; i < std::min(done, edge_count); ++i) {
        const ScanlineEdgeStep& s = t.edge_steps[static_cast<std::size_t>(i)];
        if (filled == 0) grid.fill(s.pixel, shown(s.value), grid.cell() * 0.25f);
    }
    for (const auto& row : rows) {
        if (!row) continue;
        grid.outline(row->left.coordinate, kLeftEnd, 1.5f);
        grid.outline(row->right.coordinate, kRightEnd, 1.5f);
    }
    for (int e = 0; e < 3; ++e) grid.segment(t.p[static_cast<std::size_t>(e)], t.p[static_cast<std::size_t>((e + 1) % 3)], IM_COL32(255, 255, 255, 80));
    for (int i = 0; i < 3; ++i) {
        char name[4];
        std::snprintf(name, sizeof name, "p%d", i);
        grid.label(t.p[static_cast<std::size_t>(i)], name, IM_COL32(255, 255, 255, 255));
    }
    if (done > 0) {
        const glm::ivec2 current = done <= edge_count ? t.edge_steps[static_cast<std::size_t>(done - 1)].pixel
                                                      : t.fill_steps[static_cast<std::size_t>(done - 1 - edge_count)].pixel;
        grid.outline(current, kCurrent, 2.5f);
    }
    if (const auto hovered = grid.hovered_pixel()) {
        ImGui::SetTooltip("(%d, %d)", hovered->x, hovered->y);
        if (grid.clicked(ImGuiMouseButton_Left)) {
            view.p[static_cast<std::size_t>(view.selected_vertex)] = *hovered;
            view.source = "edited";
            view.traced = false;
        }
    }
    ImGui::EndGroup();
    ImGui::SameLine();

    // The table as it stands: one line per row reached so far.
    ImGui::BeginGroup();
    ImGui::TextUnformatted("scanline table");
    constexpr ImGuiTableFlags kTable = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
    const int current_row_y = done == 0 ? std::numeric_limits<int>::min()
                              : done <= edge_count ? t.edge_steps[static_cast<std::size_t>(done - 1)].pixel.y
                                                   : t.fill_steps[static_cast<std::size_t>(done - 1 - edge_count)].pixel.y;
    if (ImGui::BeginTable("##rows", 3, kTable, ImVec2(0.0f, room_y))) {
        ImGui::TableSetupScrollFreeze(0, 1);
        for (const char* name : {"y", "left", "right"}) ImGui::TableSetupColumn(name);
        ImGui::TableHeadersRow();
        for (const auto& row : rows) {
            if (!row) continue;
            ImGui::TableNextRow();
            if (row->y == current_row_y) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, IM_COL32(110, 90, 0, 255));
            ImGui::TableNextColumn();
            ImGui::Text("%d", row->y);
            ImGui::TableNextColumn();
            if (view.numbers) {
                ImGui::Text("x %d  %g", row->left.coordinate.x, d(row->left.parameter.r));
            } else {
                color_swatch("##l", row->left.parameter);
                ImGui::SameLine();
                ImGui::Text("x %d", row->left.coordinate.x);
            }
            ImGui::TableNextColumn();
            if (view.numbers) {
                ImGui::Text("x %d  %g", row->right.coordinate.x, d(row->right.parameter.r));
            } else {
                color_swatch("##r", row->right.parameter);
                ImGui::SameLine();
                ImGui::Text("x %d", row->right.coordinate.x);
            }
            if (row->y == current_row_y && view.player.playing) ImGui::SetScrollHereY();
        }
        ImGui::EndTable();
    }
    ImGui::EndGroup();

    ImGui::Separator();
    if (done == 0) {
        ImGui::TextWrapped("%d edge pixels to trace (p0->p1, p1->p2, p2->p0), then %zu rows holding %zu pixels to fill.", edge_count,
                           t.rows.size(), t.fill_steps.size());
    } else if (done <= edge_count) {
        const ScanlineEdgeStep& s = t.edge_steps[static_cast<std::size_t>(done - 1)];
        const int a = s.edge, b = (s.edge + 1) % 3;
        ImGui::Text("edge p%d -> p%d, pixel %d at (%d, %d): alpha = %.4f", a, b, s.k, s.pixel.x, s.pixel.y, d(s.alpha));
        if (view.numbers) {
            ImGui::Text("value (1 - alpha) v%d + alpha v%d = %g", a, b, d(s.value.r));
        } else {
            color_swatch("##value", s.value);
            ImGui::SameLine();
            ImGui::Text("value (1 - alpha) c%d + alpha c%d = (%.3f, %.3f, %.3f)", a, b, d(s.value.r), d(s.value.g), d(s.value.b));
        }
        ImGui::Text("row %d: %s -> left x = %d, right x = %d", s.pixel.y, row_update_name(s.update), s.row_after.left.coordinate.x,
                    s.row_after.right.coordinate.x);
    } else {
        const ScanlineFillStep& s = t.fill_steps[static_cast<std::size_t>(done - 1 - edge_count)];
        const ColorRow& row = t.rows[s.row];
        ImGui::Text("fill row %d from x = %d to x = %d: pixel (%d, %d), alpha = %.4f", row.y, row.left.coordinate.x,
                    row.right.coordinate.x, s.pixel.x, s.pixel.y, d(s.alpha));
        if (view.numbers) {
            ImGui::Text("(1 - alpha) left + alpha right = %g", d(s.value.r));
        } else {
            color_swatch("##fill", s.value);
            ImGui::SameLine();
            ImGui::Text("(1 - alpha) left + alpha right = (%.3f, %.3f, %.3f)", d(s.value.r), d(s.value.g), d(s.value.b));
        }
    }
    ImGui::End();
}

}  // namespace app::viewer
