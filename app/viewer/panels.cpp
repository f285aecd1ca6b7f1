// [SECTION] helpers, camera, lighting, shading, view, pipeline, stats, file, warnings
#include "app/viewer/panels.h"

#include "app/scene/model_cameras_lights.h"

#include "app/viewer/models/camera_control.h"
#include "app/viewer/models/handout_scenes.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>

namespace app::viewer {
namespace {

// [SECTION] helpers

// One radio button per enumerator; returns true when this click changed `value`.
template <class E>
bool enum_radio(const char* label, E& value, E option) {
    const bool picked = ImGui::RadioButton(label, value == option);
    if (picked && value != option) {
        value = option;
        return true;
    }
    return false;
}

void hint(const char* text) {
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

}  // namespace

const char* shading_name(Shading shading) {
    switch (shading) {
        case Shading::Unlit: return "Unlit";
        case Shading::Flat: return "Flat";
        case Shading::Gouraud: return "Gouraud";
        case Shading::Phong: return "Phong";
        case Shading::Blinn: return "Blinn-Phong";
    }
    return "?";
}

// [SECTION] camera

bool camera_panel(CameraSettings& camera, const CameraSettings& home, const Model& model) {
    bool changed = false;
    if (!model.cameras.empty()) {
        // The file's own cameras (glTF): looking through one makes a look-at camera, which a drag turns into an orbit.
        // The one being looked through, if any: the camera as it came from the file, unmoved since.
        int chosen = -1;
        for (int i = 0; i < static_cast<int>(model.cameras.size()) && chosen < 0; ++i)
            if (looks_through(camera, model.cameras[static_cast<std::size_t>(i)])) chosen = i;
        const std::string label = chosen < 0 ? "orbit" : "camera " + std::to_string(chosen);
        if (ImGui::BeginCombo("file camera", label.c_str())) {
            for (int i = 0; i < static_cast<int>(model.cameras.size()); ++i) {
                const CameraDesc& c = model.cameras[static_cast<std::size_t>(i)];
                const std::string item = std::to_string(i) + ": " + (c.name.empty() ? "camera" : c.name) +
                                         (c.perspective ? " (perspective)" : " (orthographic)");
                if (ImGui::Selectable(item.c_str(), chosen == i)) {
                    camera = camera_from_file(c, model);
                    changed = true;
                }
            }
            ImGui::EndCombo();
        }
    }
    if (camera.look_at_eye) {
        const glm::vec3& eye = *camera.look_at_eye;
        ImGui::Text("Look-at camera from (%.2f, %.2f, %.2f)", static_cast<double>(eye.x), static_cast<double>(eye.y),
                    static_cast<double>(eye.z));
        if (ImGui::Button("Turn into an orbit camera")) {
            to_orbit(camera);
            changed = true;
        }
    }
    ImGui::BeginDisabled(camera.look_at_eye.has_value());
    changed |= ImGui::SliderFloat("azimuth", &camera.azimuth_deg, -180.0f, 180.0f, "%.1f deg", ImGuiSliderFlags_AlwaysClamp);
    changed |= ImGui::SliderFloat("elevation", &camera.elevation_deg, -kMaxElevationDeg, kMaxElevationDeg, "%.1f deg",
                                  ImGuiSliderFlags_AlwaysClamp);
    changed |= ImGui::SliderFloat("distance", &camera.distance, 0.01f, 1000.0f, "%.3f",
                                  ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    ImGui::EndDisabled();
    changed |= ImGui::DragFloat3("target", &camera.target.x, 0.01f);
    changed |= ImGui::Checkbox("perspective", &camera.perspective);
    if (camera.perspective)
        changed |= ImGui::SliderFloat("fov y", &camera.fov_deg, 1.0f, 170.0f, "%.1f deg", ImGuiSliderFlags_AlwaysClamp);
    else
        changed |= ImGui::SliderFloat("view height", &camera.ortho_height, 0.001f, 1000.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
    changed |= ImGui::DragFloatRange2("near / far", &camera.near_plane, &camera.far_plane, 0.01f, 1e-4f, 1e6f, "near %.4f",
                                      "far %.2f", ImGuiSliderFlags_Logarithmic);
    // The projection needs 0 < near < far.
    camera.near_plane = std::clamp(camera.near_plane, 1e-4f, 1e6f);
    camera.far_plane = std::max(camera.far_plane, camera.near_plane * 1.001f);
    if (ImGui::Button("Reset (R)")) {
        camera = home;
        changed = true;
    }
    ImGui::SameLine();
    ImGui::TextDisabled("F frames the model");
    hint("Left drag: orbit. Right or middle drag: pan. Wheel: zoom.\nR: reset the camera. F: frame the model.");
    return changed;
}

// [SECTION] lighting

bool lighting_panel(RenderSettings& settings) {
    bool changed = false;
    PhongParams& phong = settings.phong;
    changed |= ImGui::SliderFloat("Ka ambient", &phong.ka, 0.0f, 1.0f);
    changed |= ImGui::SliderFloat("Kd diffuse", &phong.kd, 0.0f, 1.0f);
    changed |= ImGui::SliderFloat("Ks specular", &phong.ks, 0.0f, 1.0f);
    changed |= ImGui::SliderFloat("shininess", &phong.shininess, 1.0f, 1024.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
    ImGui::TextUnformatted("terms");
    ImGui::SameLine();
    changed |= ImGui::Checkbox("ambient", &settings.terms.ambient);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("diffuse", &settings.terms.diffuse);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("specular", &settings.terms.specular);
    LightSettings& light = settings.light;
    changed |= ImGui::Checkbox("headlight (a point light at the eye)", &light.headlight);
    ImGui::BeginDisabled(light.headlight);
    changed |= ImGui::DragFloat3("light position", &light.position.x, 0.01f);
    changed |= ImGui::Checkbox("position in view space (else world)", &light.view_space);
    ImGui::EndDisabled();
    changed |= ImGui::ColorEdit3("light colour", &light.color.r);
    if (ImGui::Button("Handout defaults")) {
        phong = PhongParams{};
        settings.terms = LightingTerms{};
        light = LightSettings{};
        changed = true;
    }
    hint("Ka 0.2, Kd 0.8, Ks 0.6, shininess 128, white headlight (docs/conventions.md)");
    return changed;
}

// [SECTION] shading

bool shading_panel(RenderSettings& settings) {
    bool changed = false;
    constexpr Shading kAll[] = {Shading::Unlit, Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::Blinn};
    for (std::size_t i = 0; i < std::size(kAll); ++i) {
        if (i > 0) ImGui::SameLine();
        changed |= enum_radio(shading_name(kAll[i]), settings.shading, kAll[i]);
    }
    hint("Keys 1 to 5 pick these too.");
    ImGui::TextUnformatted("texture filter");
    ImGui::SameLine();
    bool filter_changed = enum_radio("nearest", settings.filter, Filter::Nearest);
    ImGui::SameLine();
    filter_changed |= enum_radio("bilinear", settings.filter, Filter::Bilinear);
    ImGui::SameLine();
    filter_changed |= enum_radio("trilinear", settings.filter, Filter::Trilinear);
    if (filter_changed) settings.override_filter = true;  // a choice here wins over the materials' own filters
    changed |= filter_changed;
    changed |= ImGui::Checkbox("sRGB output", &settings.srgb);
    return changed;
}

// [SECTION] view

bool view_panel(RenderSettings& settings, DisplaySettings& display) {
    bool changed = false;
    changed |= enum_radio("shaded", settings.view, ViewMode::Shaded);
    ImGui::SameLine();
    changed |= enum_radio("wireframe", settings.view, ViewMode::Wireframe);
    ImGui::SameLine();
    changed |= enum_radio("wireframe over shading", settings.view, ViewMode::ShadedWireframe);
    changed |= enum_radio("depth", settings.view, ViewMode::Depth);
    ImGui::SameLine();
    changed |= enum_radio("normals", settings.view, ViewMode::Normals);
    ImGui::SameLine();
    changed |= enum_radio("overdraw", settings.view, ViewMode::Overdraw);
    if (settings.view == ViewMode::Wireframe || settings.view == ViewMode::ShadedWireframe)
        changed |= ImGui::ColorEdit3("wire colour", &settings.wireframe_color.r);
    if (settings.view == ViewMode::Overdraw)
        ImGui::TextDisabled("fragments per pixel: green 1, yellow 2, orange 4, red 8+\n(a saved frame keeps the count in red)");
    if (settings.view == ViewMode::Depth) {
        ImGui::TextUnformatted("depth as");
        ImGui::SameLine();
        changed |= enum_radio("linear distance", settings.depth_view, DepthView::Linear);
        ImGui::SameLine();
        changed |= enum_radio("handout 255 (z+1)/2", settings.depth_view, DepthView::Handout);
    }
    ImGui::Separator();
    changed |= ImGui::Checkbox("fit a 2D scene to the window", &display.fit_2d_canvas);
    hint("A scene with only 2D primitives renders at its own size (its pixel coordinates),\n"
         "shown zoomed so that its pixels are visible. Off: it renders at the window's size.");
    ImGui::Checkbox("depth probe", &display.depth_probe);
    hint("Depth under the cursor: the stored window depth, NDC z and, in a 3D scene, the view distance.");
    ImGui::SameLine();
    ImGui::Checkbox("scanline overlay", &display.scanline_overlay);
    hint("The spans of the triangle under the cursor, as the scanline fill walks them.");
    ImGui::SameLine();
    ImGui::Checkbox("axes", &display.axes);
    ImGui::Checkbox("Bresenham steps", &display.show_bresenham_steps);
    ImGui::SameLine();
    ImGui::Checkbox("scanline steps", &display.show_scanline_steps);
    return changed;
}

// [SECTION] pipeline

bool pipeline_panel(RenderSettings& settings, CameraSettings& camera, DisplaySettings& display) {
    bool changed = false;
    ImGui::TextUnformatted("rasterizer");
    ImGui::SameLine();
    changed |= enum_radio("half-space", settings.rasterizer, RasterizerKind::Halfspace);
    ImGui::SameLine();
    changed |= enum_radio("scanline (handout)", settings.rasterizer, RasterizerKind::Scanline);
    changed |= ImGui::Checkbox("cull back faces", &settings.cull_back);
    ImGui::TextUnformatted("interpolation");
    ImGui::SameLine();
    changed |= enum_radio(settings.rasterizer == RasterizerKind::Halfspace ? "rasterizer's (perspective)" : "rasterizer's (affine)",
                          settings.interpolation, Interpolation::RasterizersOwn);
    ImGui::SameLine();
    changed |= enum_radio("perspective-correct", settings.interpolation, Interpolation::PerspectiveCorrect);
    ImGui::SameLine();
    changed |= enum_radio("affine", settings.interpolation, Interpolation::Affine);
    hint("Affine: varyings are interpolated in screen space, as the handout does; the scanline rasterizer's own way.\n"
         "Perspective-correct: as OpenGL, the half-space rasterizer's own way.");
    ImGui::TextUnformatted("anti-aliasing");
    ImGui::SameLine();
    ImGui::BeginDisabled(settings.rasterizer != RasterizerKind::Halfspace);
    for (const int samples : {1, 2, 4, 8, 16}) {
        if (samples > 1) ImGui::SameLine();
        const std::string label = samples == 1 ? std::string("off") : std::to_string(samples) + "x";
        changed |= enum_radio(label.c_str(), settings.msaa, samples);
    }
    ImGui::SameLine();
    changed |= ImGui::Checkbox("per sample", &settings.sample_shading);
    ImGui::EndDisabled();
    hint("Multisampling: coverage and depth at N samples per pixel, one shading per pixel and triangle, then the mean.\n"
         "Per sample: shade every sample (supersampling), N times the shading. The half-space rasterizer only.");
    ImGui::TextUnformatted("depth");
    ImGui::SameLine();
    changed |= enum_radio("standard", settings.depth, DepthMode::Standard);
    ImGui::SameLine();
    changed |= enum_radio("reversed-Z", settings.depth, DepthMode::Reversed);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("infinite far", &camera.infinite_far);
    hint("Reversed-Z: near at 1, far at 0, greater-than test: the float z-buffer keeps its precision far away.\n"
         "Infinite far: no far plane (perspective); with standard depth, distant surfaces then fight.");
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    changed |= ImGui::SliderInt("threads", &settings.threads, 0, 2 * cores, settings.threads == 0 ? "one per core" : "%d",
                                ImGuiSliderFlags_AlwaysClamp);
    changed |= ImGui::SliderFloat("resolution scale", &display.resolution_scale, 0.1f, 2.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    hint("The CPU frame is the window's size times this; below 1 its pixels show as blocks.");
    ImGui::Checkbox("vsync", &display.vsync);
    ImGui::SameLine();
    changed |= ImGui::Checkbox("render every frame", &display.continuous);
    hint("Off (default): a new frame is rendered only when the settings, the camera, the window or the scene change.\n"
         "On: every loop iteration renders, to measure the frame rate.");
    return changed;
}

bool view_source_panel(DisplaySettings& display, const GlCompareReport& report) {
    ImGui::TextUnformatted("show");
    ImGui::SameLine();
    bool changed = enum_radio("CPU", display.view_source, ViewSource::Cpu);
    ImGui::SameLine();
    changed |= enum_radio("OpenGL", display.view_source, ViewSource::Gl);
    ImGui::SameLine();
    changed |= enum_radio("diff", display.view_source, ViewSource::Diff);
    hint("OpenGL: the same scene drawn by GLSL shaders that compute what shaders_cpu/ computes, same matrices,\n"
         "lighting and culling, into an offscreen framebuffer of the CPU frame's size.\n"
         "diff: max channel difference per pixel, black = equal, then violet (1 step), blue (4), cyan (16),\n"
         "yellow (64), red (255).");
    if (display.view_source == ViewSource::Cpu) return changed;
    if (!report.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", report.error.c_str());
        ImGui::PopStyleColor();
        return changed;
    }
    if (!report.drawn) return changed;
    const FrameDiff& d = report.diff;
    if (d.valid) {
        char psnr[32];
        if (std::isinf(d.psnr_db)) std::snprintf(psnr, sizeof psnr, "inf (equal)");
        else std::snprintf(psnr, sizeof psnr, "%.1f dB", d.psnr_db);
        ImGui::Text("max diff %d  RMSE %.4f  PSNR %s", d.max_diff, d.rmse, psnr);
        ImGui::Text("%ld of %ld pixels differ, %ld by more than 1 step", d.differing, d.pixels, d.beyond_one);
        ImGui::Text("coverage mismatches (drawn by one side only) %ld", d.coverage_mismatch);
    }
    ImGui::TextDisabled("GL draw %.2f ms, read-back %.2f ms", report.draw_ms, report.read_ms);
    if (!report.note.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));
        ImGui::TextWrapped("%s", report.note.c_str());
        ImGui::PopStyleColor();
    }
    return changed;
}

// [SECTION] stats

std::vector<float> FrameTimeHistory::ordered() const {
    std::vector<float> out;
    out.reserve(static_cast<std::size_t>(count_));
    const int first = count_ < kSize ? 0 : next_;
    for (int i = 0; i < count_; ++i) out.push_back(values_[static_cast<std::size_t>((first + i) % kSize)]);
    return out;
}

float FrameTimeHistory::average() const {
    if (count_ == 0) return 0.0f;
    float sum = 0.0f;
    for (int i = 0; i < count_; ++i) sum += values_[static_cast<std::size_t>(i)];
    return sum / static_cast<float>(count_);
}

float FrameTimeHistory::maximum() const {
    float m = 0.0f;
    for (int i = 0; i < count_; ++i) m = std::max(m, values_[static_cast<std::size_t>(i)]);
    return m;
}

bool stats_panel(const FrameReport& report, const FrameTimeHistory& history, const ErrorMeasurement& measurement) {
    const FrameStats& s = report.stats;
    ImGui::Text("%.1f fps, %.2f ms per frame, CPU frame %d x %d", static_cast<double>(report.fps), report.frame_ms, report.frame_width,
                report.frame_height);
    ImGui::Text("render %.2f  upload %.2f  UI %.2f  present %.2f ms", s.ms, report.upload_ms, report.ui_ms, report.present_ms);
    // Frames are rendered only when something changes, so the render time above is the last render's.
    if (report.rendered)
        ImGui::Text("rendered this frame (%d renders in %d frames)", report.renders, report.loop_frame);
    else
        ImGui::TextDisabled("last render: frame %d, %.1f s ago (%d renders in %d frames)", report.last_render_frame,
                            report.seconds_since_render, report.renders, report.loop_frame);
    const std::vector<float> times = history.ordered();
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "avg %.2f ms, max %.2f ms", static_cast<double>(history.average()),
                  static_cast<double>(history.maximum()));
    ImGui::PlotLines("##frame times", times.data(), static_cast<int>(times.size()), 0, overlay, 0.0f,
                     std::max(1.0f, 1.25f * history.maximum()), ImVec2(ImGui::GetContentRegionAvail().x, 60.0f));
    if (ImGui::BeginTable("##triangles", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame)) {
        for (const char* name : {"in", "clipped", "culled", "drawn", "fragments"}) ImGui::TableSetupColumn(name);
        ImGui::TableHeadersRow();
        ImGui::TableNextRow();
        for (const std::uint64_t v : {s.triangles_in, s.triangles_clipped, s.triangles_culled, s.triangles_drawn, s.fragments_shaded}) {
            ImGui::TableNextColumn();
            ImGui::Text("%llu", static_cast<unsigned long long>(v));
        }
        ImGui::EndTable();
    }
    const bool measure = ImGui::Button("Measure error");
    hint("Renders the converged image of this view (8 x 8 samples per pixel, Phong per fragment, trilinear; fewer samples "
         "for a large frame) and compares the CPU frame with it, in 8-bit steps: docs/report.md. One render at 64 times "
         "the pixels: the window waits for it.");
    const ErrorMeasurement& m = measurement;
    if (!m.why_not.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", m.why_not.c_str());
        ImGui::PopStyleColor();
    } else if (m.measured) {
        ImGui::Text("rmse %.3f  PSNR %.2f dB  max %.1f  > 2 steps %.2f%%", m.error.rmse, m.error.psnr_db, m.error.max_abs, m.error.pct_over_2);
        const bool stale = m.render != report.renders;
        ImGui::TextDisabled("ground truth %d x %d samples at %d x %d in %.0f ms%s", m.grid, m.grid, m.width, m.height, m.truth_ms,
                            stale ? "; the frame changed since" : "");
    } else {
        // Two lines as the result has, so that the window's first fit leaves room for it.
        ImGui::TextDisabled("rmse -  PSNR -  max -  > 2 steps -");
        ImGui::TextDisabled("against the converged image of this view");
    }
    return measure;
}

// [SECTION] file

namespace {

// The folder's entries under the Open field: a click on a folder goes into it, a click on a file opens it.
FileRequest file_picker(FilePanelState& state) {
    FileRequest request;
    ImGui::TextDisabled("%s", state.listing.folder.string().c_str());
    const float height = 10.0f * ImGui::GetTextLineHeightWithSpacing();
    std::optional<std::filesystem::path> enter;
    if (ImGui::BeginChild("##files", ImVec2(0.0f, height), true)) {
        if (!state.listing.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", state.listing.error.c_str());
        for (const FileBrowserEntry& entry : state.listing.entries) {
            const std::string label = entry.is_folder ? entry.name + "/" : entry.name;
            if (!ImGui::Selectable(label.c_str())) continue;
            const std::filesystem::path path = entry.name == ".." ? state.listing.folder.parent_path() : state.listing.folder / entry.name;
            if (entry.is_folder) enter = path;
            else {
                state.open_path = path.string();
                state.browsing = false;
                request = {FileRequest::Kind::Open, state.open_path};
            }
        }
    }
    ImGui::EndChild();
    if (enter) state.listing = list_folder(*enter);  // after the loop: the loop reads the listing
    return request;
}

}  // namespace

FileRequest file_panel(FilePanelState& state, const Scene& scene) {
    FileRequest request;
    ImGui::TextWrapped("Scene: %s (%d x %d, %zu 2D primitives, %zu meshes)", scene.name.c_str(), scene.width, scene.height,
                       scene.draws.size(), scene.model.meshes.size());
    const bool entered = ImGui::InputText("##open", &state.open_path, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Open") || entered) && !state.open_path.empty()) request = {FileRequest::Kind::Open, state.open_path};
    ImGui::SameLine();
    if (ImGui::Button(state.browsing ? "Close list" : "Browse")) {
        state.browsing = !state.browsing;
        if (state.browsing) {
            // Start where the Open field points, else in the working folder.
            std::error_code error;
            const std::filesystem::path typed(state.open_path);
            const std::filesystem::path start = std::filesystem::is_directory(typed, error) ? typed
                                                : !typed.parent_path().empty() && std::filesystem::is_directory(typed.parent_path(), error)
                                                    ? typed.parent_path()
                                                    : std::filesystem::path(".");
            state.listing = list_folder(start);
        }
    }
    if (state.browsing) {
        if (const FileRequest picked = file_picker(state); picked.kind != FileRequest::Kind::None) request = picked;
    } else {
        ImGui::TextDisabled("or drop a file on the window");
    }
    ImGui::InputText("##frame", &state.frame_path);
    ImGui::SameLine();
    if (ImGui::Button("Save frame")) request = {FileRequest::Kind::SaveFrame, state.frame_path};
    hint("The CPU frame alone, at its own resolution (PNG or PPM).");
    ImGui::InputText("##window", &state.window_path);
    ImGui::SameLine();
    if (ImGui::Button("Save window")) request = {FileRequest::Kind::SaveWindow, state.window_path};
    hint("The whole window, panels included, as it is on screen.");
    if (!state.message.empty()) {
        if (state.message_is_error) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", state.message.c_str());
        if (state.message_is_error) ImGui::PopStyleColor();
    }
    return request;
}

// [SECTION] handout

FileRequest handout_panel() {
    FileRequest request;
    // Where the executable lies does not change while it runs: looked up once, not on every frame.
    static const std::optional<std::filesystem::path> scenes = asset_scenes_dir();
    if (!scenes) {
        ImGui::TextWrapped("The asset scenes are not installed beside this rendu (share/rendu/assets/scenes).");
        return request;
    }
    const char* section = "";
    bool section_open = false;
    for (const HandoutScene& scene : handout_scenes()) {
        if (std::string_view(scene.section) != section) {
            if (section_open) ImGui::TreePop();
            section = scene.section;
            section_open = ImGui::TreeNode(section);
        }
        if (!section_open) continue;
        const std::string label = std::string(scene.caption) + (scene.needs_handout_data ? "  (handout data)" : "");
        if (ImGui::Selectable(label.c_str())) request = {FileRequest::Kind::Open, (*scenes / scene.file).string(), scene.needs_handout_data};
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("assets/scenes/%s", scene.file);
    }
    if (section_open) ImGui::TreePop();
    return request;
}

// [SECTION] warnings

void warnings_panel(const std::vector<std::string>& warnings) {
    if (warnings.empty()) return;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));
    ImGui::Text("%zu loader warning%s", warnings.size(), warnings.size() == 1 ? "" : "s");
    ImGui::PopStyleColor();
    // Room for two wrapped lines per warning, up to eight lines; more scroll.
    const float height = std::min(8.0f, 2.0f * static_cast<float>(warnings.size())) * ImGui::GetTextLineHeightWithSpacing();
    if (ImGui::BeginChild("##warnings", ImVec2(0.0f, height + 8.0f), true)) {
        for (const std::string& w : warnings) ImGui::TextWrapped("%s", w.c_str());
    }
    ImGui::EndChild();
}

}  // namespace app::viewer
