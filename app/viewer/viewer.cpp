// The viewer's window, main loop and input: GL 3.3 core window (GLFW, no loader library), a CPU frame through
// render_frame whenever something changed (settings, camera, window, scene), the OpenGL reference view and the diff
// heatmap, upload into one RGBA8 texture, ImGui panels and overlays, mouse camera, drop, screenshots, input replay.
// [SECTION] set-up and teardown, input, replay, the frame, the UI
#include "app/viewer/viewer.h"

#include "app/io/image_io.h"
#include "app/render/renderer.h"
#include "app/report/report.h"
#include "app/scene/error.h"
#include "app/viewer/gl_present.h"
#include "app/viewer/gl_scene_view.h"
#include "app/viewer/models/camera_control.h"
#include "app/viewer/models/frame_diff.h"
#include "app/viewer/models/frame_placement.h"
#include "app/viewer/models/handout_scenes.h"
#include "app/viewer/models/mouse_camera.h"
#include "app/viewer/models/replay_player.h"
#include "app/viewer/overlays.h"
#include "app/viewer/panels.h"
#include "app/viewer/step_windows.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <new>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace app::viewer {
namespace {

constexpr int kDefaultWindowWidth = 1280, kDefaultWindowHeight = 720;
constexpr float kSettingsWidth = 440.0f;  // the widest panel row, the shading models, fits
constexpr float kStatsWidth = 400.0f;
const raster::Color kMarginColor{0.11f, 0.11f, 0.12f};

// [SECTION] set-up and teardown

std::string g_glfw_error;  // GLFW reports errors through a C callback with no user pointer

void record_glfw_error(int code, const char* description) {
    g_glfw_error = description ? description : ("GLFW error " + std::to_string(code));
}

struct GlfwLibrary {
    bool ok = false;
    GlfwLibrary() {
        glfwSetErrorCallback(record_glfw_error);
        ok = glfwInit() == GLFW_TRUE;
    }
    ~GlfwLibrary() {
        if (ok) glfwTerminate();
    }
};

struct WindowDeleter {
    void operator()(GLFWwindow* window) const { glfwDestroyWindow(window); }
};
using WindowPtr = std::unique_ptr<GLFWwindow, WindowDeleter>;

// Where ImGui remembers the windows' places between runs: $XDG_CONFIG_HOME/rendu/imgui.ini, else ~/.config/rendu/.
// Empty for a scripted run (a replay, a screenshot, --quit-after), which starts from the same layout every time so
// that its screenshots stay comparable, and when no such folder can be made.
std::string layout_file(const Options& options) {
    if (!options.replay.empty() || !options.screenshot.empty() || options.quit_after > 0) return {};
    std::filesystem::path config;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg != nullptr && *xdg == '/') config = xdg;
    else if (const char* home = std::getenv("HOME"); home != nullptr && *home == '/') config = std::filesystem::path(home) / ".config";
    else return {};
    std::error_code error;
    std::filesystem::create_directories(config / "rendu", error);
    return error ? std::string() : (config / "rendu" / "imgui.ini").string();
}

struct ImGuiSession {
    bool platform = false, renderer = false;
    std::string ini_path;  // ImGui keeps the pointer: it lives as long as the context
    ImGuiSession(GLFWwindow* window, std::string layout) : ini_path(std::move(layout)) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = ini_path.empty() ? nullptr : ini_path.c_str();
        ImGui::StyleColorsDark();
        // Chains to the callbacks the viewer installed before, so that both see every event.
        platform = ImGui_ImplGlfw_InitForOpenGL(window, true);
        renderer = platform && ImGui_ImplOpenGL3_Init("#version 330");
    }
    ~ImGuiSession() {
        if (renderer) ImGui_ImplOpenGL3_Shutdown();
        if (platform) ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
};

int glfw_key(const std::string& name) {
    if (name.size() == 1) {
        const char ch = name[0];
        if (ch >= 'A' && ch <= 'Z') return GLFW_KEY_A + (ch - 'A');
        if (ch >= '0' && ch <= '9') return GLFW_KEY_0 + (ch - '0');
    }
    if (name == "ESCAPE") return GLFW_KEY_ESCAPE;
    if (name == "SPACE") return GLFW_KEY_SPACE;
    if (name == "TAB") return GLFW_KEY_TAB;
    if (name == "ENTER") return GLFW_KEY_ENTER;
    return GLFW_KEY_UNKNOWN;
}

class Viewer {
public:
    Viewer(GLFWwindow* window, const Options& options, Scene scene, const ViewerHooks& hooks)
        : window_(window), options_(options), hooks_(hooks), scene_(std::move(scene)) {
        home_camera_ = scene_.camera;
        camera_ = home_camera_;
        settings_ = scene_.settings;
        display_.vsync = options.vsync;
        display_.resolution_scale = options.scale;
        display_.view_source = options.view_source;
        display_.continuous = options.continuous;
        if (!options.replay.empty()) replay_ = ReplayPlayer(load_replay(options.replay));
        glfwSetWindowUserPointer(window_, this);
        glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
            self(w).on_mouse_button(button, action == GLFW_PRESS);
        });
        glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
            self(w).on_cursor({static_cast<float>(x), static_cast<float>(y)});
        });
        glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { self(w).on_scroll(static_cast<float>(dy)); });
        glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
            if (action == GLFW_PRESS) self(w).on_key(key);
        });
        glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
            for (int i = 0; i < count; ++i) self(w).dropped_.emplace_back(paths[i]);
        });
    }

    bool start(std::string& error) { return presenter_.init(error); }
    void run();
    void print_summary() const;

private:
    static Viewer& self(GLFWwindow* window) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(window)); }

    // [SECTION] input

    // ImGui's capture flags come from the last frame, the state the user saw when they pressed.
    void on_mouse_button(int button, bool pressed) { mouse_.button(button, pressed, ImGui::GetIO().WantCaptureMouse); }
    void on_cursor(const glm::vec2& position) {
        int width = 0, height = 0;
        glfwGetWindowSize(window_, &width, &height);
        dirty_ |= mouse_.move(position, camera_, static_cast<float>(height));
    }
    void on_scroll(float steps) { dirty_ |= mouse_.scroll(steps, ImGui::GetIO().WantCaptureMouse, camera_); }
    void on_key(int key) {
        if (ImGui::GetIO().WantCaptureKeyboard) return;
        // Every key below but T and Escape changes the camera or the shading.
        if (key != GLFW_KEY_T && key != GLFW_KEY_ESCAPE) dirty_ = true;
        switch (key) {
            case GLFW_KEY_R: camera_ = home_camera_; break;
            case GLFW_KEY_F: frame_model(camera_, scene_); break;
            case GLFW_KEY_1: settings_.shading = Shading::Unlit; break;
            case GLFW_KEY_2: settings_.shading = Shading::Flat; break;
            case GLFW_KEY_3: settings_.shading = Shading::Gouraud; break;
            case GLFW_KEY_4: settings_.shading = Shading::Phong; break;
            case GLFW_KEY_5: settings_.shading = Shading::Blinn; break;
            case GLFW_KEY_T:
                if (hovered_triangle_) {
                    load_triangle(scanline_view_, *hovered_triangle_);
                    display_.show_scanline_steps = true;
                }
                break;
            case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window_, GLFW_TRUE); break;
            default: break;
        }
    }

    void apply_replay_events(int frame);
    // needs_handout_data: a handout scene, whose failure to load says how to give the handout's data.
    void open_file(const std::string& path, bool needs_handout_data = false);
    void handle(const FileRequest& request);
    void save_frame(const std::string& path);
    void save_window(const std::string& path, int width, int height);
    void draw_frame(bool final_frame);
    void draw_ui(float seconds);
    void render(bool canvas);
    void measure_frame_error();
    // Idle: nothing to render, no script to play, nobody counting frames. The loop then waits for events.
    bool idle() const {
        return !dirty_ && !display_.continuous && replay_.done() && options_.quit_after == 0 && quiet_frames_ > 3;
    }

    GLFWwindow* window_;
    const Options& options_;
    const ViewerHooks& hooks_;
    Scene scene_;
    CameraSettings home_camera_, camera_;
    RenderSettings settings_;
    DisplaySettings display_;
    FilePanelState file_state_;
    BresenhamStepView bresenham_view_;
    ScanlineStepView scanline_view_;
    FramePresenter presenter_;
    raster::Framebuffer frame_;
    FramePlacement placement_;
    std::vector<PanelRect> panel_rects_;  // the panels drawn this frame: a fitted 2D frame sits beside them
    FrameReport report_;
    FrameTimeHistory history_;
    std::optional<PickedTriangle> hovered_triangle_;
    GlSceneView gl_view_;
    GlCompareReport gl_report_;
    ErrorMeasurement error_measurement_;
    raster::Image<raster::Rgba8> heatmap_;
    raster::Image<raster::Rgba8> overdraw_heat_;  // the overdraw view's counts in colour, for the screen only
    std::uint64_t scene_generation_ = 0;     // bumped on every load: the GL view re-uploads its meshes
    bool dirty_ = true;                       // something the frame depends on changed since it was rendered
    bool last_canvas_ = false;
    ViewSource shown_source_ = ViewSource::Cpu;
    int quiet_frames_ = 0;                    // loop iterations since the last render
    int renders_ = 0, last_render_frame_ = 0;
    double last_render_time_ = 0.0, render_ms_sum_ = 0.0;

    MouseCamera mouse_;
    std::vector<std::string> dropped_;
    std::vector<std::string> window_shots_;   // saved at the end of this frame
    ReplayPlayer replay_;
    bool applied_vsync_ = false, vsync_known_ = false;
    int frames_ = 0, drawn_frames_ = 0;
    double started_ = 0.0, last_time_ = 0.0;
    double frame_ms_total_ = 0.0;
};

// [SECTION] replay

void Viewer::apply_replay_events(int frame) {
    using Kind = ReplayEvent::Kind;
    for (const ReplayEvent& e : replay_.take_due(frame)) {
        switch (e.kind) {
            case Kind::Move:
                glfwSetCursorPos(window_, e.position.x, e.position.y);  // so that the real pointer agrees
                on_cursor(e.position);
                break;
            case Kind::Press:
            case Kind::Release: on_mouse_button(static_cast<int>(e.button), e.kind == Kind::Press); break;
            case Kind::Scroll: on_scroll(e.scroll); break;
            case Kind::Key: on_key(glfw_key(e.key)); break;
            case Kind::Resize: glfwSetWindowSize(window_, e.size.x, e.size.y); break;
            case Kind::Iconify: glfwIconifyWindow(window_); break;
            case Kind::Restore: glfwRestoreWindow(window_); break;
            case Kind::Screenshot: window_shots_.push_back(e.path); break;
            case Kind::Drop: dropped_.push_back(e.path); break;
            case Kind::Quit: glfwSetWindowShouldClose(window_, GLFW_TRUE); break;
        }
    }
}

// [SECTION] the frame

void Viewer::open_file(const std::string& path, bool needs_handout_data) {
    if (!hooks_.load_scene) {
        file_state_.message = "opening files is not available in this build";
        file_state_.message_is_error = true;
        return;
    }
    try {
        scene_ = hooks_.load_scene(path);
        ++scene_generation_;
        dirty_ = true;
        home_camera_ = scene_.camera;
        camera_ = home_camera_;
        settings_ = scene_.settings;
        file_state_.open_path = path;
        file_state_.message = "opened " + path;
        file_state_.message_is_error = false;
        glfwSetWindowTitle(window_, ("rendu - " + scene_.name).c_str());
        // The same lines as headless mode prints, so that a scripted session can be checked from its log.
        if (!options_.quiet) {
            std::fprintf(stderr, "rendu: opened %s\n", path.c_str());
            for (const std::string& warning : scene_.model.warnings) std::fprintf(stderr, "rendu: warning: %s\n", warning.c_str());
        }
    } catch (const InputError& e) {
        file_state_.message = needs_handout_data ? missing_handout_data_message(e.what()) : e.what();
        file_state_.message_is_error = true;
        if (!options_.quiet) std::fprintf(stderr, "rendu: %s\n", e.what());
    }
}

void Viewer::handle(const FileRequest& request) {
    switch (request.kind) {
        case FileRequest::Kind::Open: open_file(request.path, request.needs_handout_data); break;
        case FileRequest::Kind::SaveFrame: save_frame(request.path); break;
        case FileRequest::Kind::SaveWindow:
            window_shots_.push_back(request.path);
            file_state_.message = "saved the window to " + request.path;
            file_state_.message_is_error = false;
            break;
        case FileRequest::Kind::None: break;
    }
}

void Viewer::save_frame(const std::string& path) {
    try {
        Rgb8Image image;
        image.width = frame_.width();
        image.height = frame_.height();
        image.rgb.reserve(frame_.color.size() * 3);
        for (std::size_t i = 0; i < frame_.color.size(); ++i) {
            const raster::Rgba8 p = frame_.color.data()[i];
            image.rgb.insert(image.rgb.end(), {p.r, p.g, p.b});
        }
        write_image(path, image);
        file_state_.message = "saved the frame to " + path;
        file_state_.message_is_error = false;
    } catch (const InputError& e) {
        file_state_.message = e.what();
        file_state_.message_is_error = true;
    }
}

void Viewer::save_window(const std::string& path, int width, int height) {
    write_image(path, read_back_buffer(width, height));
    if (!options_.quiet) std::fprintf(stderr, "rendu: saved the window (%d x %d) to %s\n", width, height, path.c_str());
}

void Viewer::run() {
    glfwSetWindowTitle(window_, ("rendu - " + scene_.name).c_str());
    if (!options_.quiet)
        for (const std::string& warning : scene_.model.warnings) std::fprintf(stderr, "rendu: warning: %s\n", warning.c_str());
    started_ = last_time_ = glfwGetTime();
    bool final_frame_drawn = false;
    for (;;) {
        const bool closing = glfwWindowShouldClose(window_) || (options_.quit_after > 0 && frames_ >= options_.quit_after);
        if (closing) {
            // --screenshot without --quit-after: the window as it was, drawn once more and saved.
            if (options_.screenshot.empty() || final_frame_drawn || options_.quit_after > 0) break;
            final_frame_drawn = true;
            draw_frame(true);
            break;
        }
        // Nothing changed: sleep until an event (or half a second, for the "last rendered" clock) instead of spinning.
        if (idle()) glfwWaitEventsTimeout(0.5);
        else glfwPollEvents();
        ++frames_;
        apply_replay_events(frames_);
        if (glfwWindowShouldClose(window_)) continue;
        draw_frame(options_.quit_after > 0 && frames_ == options_.quit_after);
    }
}

void Viewer::draw_frame(bool final_frame) {
    const double now = glfwGetTime();
    const float seconds = static_cast<float>(now - last_time_);
    report_.frame_ms = 1000.0 * (now - last_time_);
    last_time_ = now;

    int fb_width = 0, fb_height = 0, width = 0, height = 0;
    glfwGetFramebufferSize(window_, &fb_width, &fb_height);
    glfwGetWindowSize(window_, &width, &height);
    if (fb_width <= 0 || fb_height <= 0 || width <= 0 || height <= 0 || glfwGetWindowAttrib(window_, GLFW_ICONIFIED)) {
        // Minimised: nothing to draw into. Wait for events instead of spinning.
        if (!window_shots_.empty() && !options_.quiet) std::fprintf(stderr, "rendu: window minimised, screenshot skipped\n");
        window_shots_.clear();
        glfwWaitEventsTimeout(0.05);
        return;
    }
    if (!vsync_known_ || applied_vsync_ != display_.vsync) {
        glfwSwapInterval(display_.vsync ? 1 : 0);
        applied_vsync_ = display_.vsync;
        vsync_known_ = true;
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (const ReplayedMouse& replayed = replay_.mouse(); replayed.position) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = ImVec2(replayed.position->x, replayed.position->y);
        for (std::size_t b = 0; b < replayed.down.size(); ++b) io.MouseDown[b] = io.MouseDown[b] || replayed.down[b];
        io.MouseWheel += replay_.take_wheel();
    } else {
        replay_.take_wheel();
    }
    ImGui::NewFrame();
    const double ui_start = glfwGetTime();

    if (!dropped_.empty()) {
        const std::string path = dropped_.front();
        dropped_.clear();
        open_file(path);
    }
    draw_ui(seconds);
    double ui_seconds = glfwGetTime() - ui_start;

    // The CPU frame: a 2D-only scene at its own size (its primitives are in its pixels), else the window's size.
    // It is rendered again only when something it depends on changed.
    const glm::vec2 window_size(static_cast<float>(width), static_cast<float>(height));
    const bool canvas = !scene_.has_3d() && display_.fit_2d_canvas;
    if (!canvas) {
        const int w = std::max(1, static_cast<int>(std::lround(static_cast<float>(fb_width) * display_.resolution_scale)));
        const int h = std::max(1, static_cast<int>(std::lround(static_cast<float>(fb_height) * display_.resolution_scale)));
        if (w != frame_.width() || h != frame_.height()) {
            frame_.resize(w, h);
            dirty_ = true;
        }
    }
    if (canvas != last_canvas_ || display_.view_source != shown_source_) dirty_ = true;
    report_.rendered = dirty_ || display_.continuous;
    if (report_.rendered) render(canvas);
    else ++quiet_frames_;
    placement_ = canvas ? fit_frame_beside({frame_.width(), frame_.height()}, window_size, panel_rects_.data(), panel_rects_.size())
                        : fill_window({frame_.width(), frame_.height()}, window_size);
    report_.frame_width = frame_.width();
    report_.frame_height = frame_.height();
    report_.fps = ImGui::GetIO().Framerate;
    report_.loop_frame = frames_;
    report_.renders = renders_;
    report_.last_render_frame = last_render_frame_;
    report_.seconds_since_render = now - last_render_time_;
    history_.push(static_cast<float>(report_.frame_ms));
    ++drawn_frames_;
    if (drawn_frames_ > 1) frame_ms_total_ += report_.frame_ms;  // the first iteration's time includes start-up

    // Overlays read the frame just rendered.
    const double overlays_start = glfwGetTime();
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse(io.MousePos.x, io.MousePos.y);
    const auto pixel = io.WantCaptureMouse || mouse_.dragging() ? std::nullopt : placement_.pixel_at(mouse);
    hovered_triangle_.reset();
    if (display_.axes) axes_overlay(camera_, window_size - glm::vec2(60.0f, 60.0f), 36.0f);
    if (pixel && display_.scanline_overlay) {
        hovered_triangle_ = hooks_.pick_triangle
                                ? hooks_.pick_triangle(scene_, camera_, settings_, {frame_.width(), frame_.height()}, *pixel)
                                : pick_triangle(scene_, camera_, settings_, {frame_.width(), frame_.height()}, *pixel);
        if (hovered_triangle_) {
            scanline_overlay(*hovered_triangle_, placement_, *pixel);
            triangle_pipeline_window(scene_, camera_, settings_, {frame_.width(), frame_.height()}, *hovered_triangle_);
        }
    }
    if (pixel && display_.depth_probe && !hovered_triangle_) depth_probe(frame_, placement_, camera_, settings_.depth, *pixel, scene_.has_3d());
    ImGui::Render();
    const double present_start = glfwGetTime();
    ui_seconds += present_start - overlays_start;
    report_.ui_ms = 1000.0 * ui_seconds;

    // Window coordinates to framebuffer pixels (they differ on high-DPI screens).
    const glm::vec2 to_pixels(static_cast<float>(fb_width) / window_size.x, static_cast<float>(fb_height) / window_size.y);
    const glm::vec2 corner = placement_.origin * to_pixels, extent = placement_.size * to_pixels;
    presenter_.draw({static_cast<int>(std::lround(corner.x)), static_cast<int>(std::lround(corner.y)),
                     static_cast<int>(std::lround(extent.x)), static_cast<int>(std::lround(extent.y))},
                    fb_width, fb_height, kMarginColor);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (final_frame && !options_.screenshot.empty()) window_shots_.push_back(options_.screenshot);
    for (const std::string& path : window_shots_) save_window(path, fb_width, fb_height);
    window_shots_.clear();
    glfwSwapBuffers(window_);
    report_.present_ms = 1000.0 * (glfwGetTime() - present_start);
}

// The CPU frame, and for the OpenGL and diff views the GL drawing of the same scene and settings at the same size,
// compared pixel by pixel; then what is shown is uploaded.
void Viewer::render(bool canvas) {
    report_.stats = render_frame(scene_, camera_, settings_, frame_, !canvas);
    render_ms_sum_ += report_.stats.ms;
    ++renders_;
    last_render_frame_ = frames_;
    last_render_time_ = glfwGetTime();
    dirty_ = false;
    quiet_frames_ = 0;
    last_canvas_ = canvas;
    shown_source_ = display_.view_source;
    const raster::Image<raster::Rgba8>* shown = &frame_.color;
    gl_report_.drawn = false;
    if (display_.view_source != ViewSource::Cpu && gl_report_.error.empty()) {
        try {
            gl_view_.render(scene_, scene_generation_, camera_, settings_, frame_.width(), frame_.height());
            const bool heat = display_.view_source == ViewSource::Diff;
            gl_report_.diff = compare_frames(frame_.color, gl_view_.color(), &frame_.depth, &gl_view_.depth(), heat ? &heatmap_ : nullptr);
            gl_report_.note = gl_view_.note();
            gl_report_.draw_ms = gl_view_.draw_ms();
            gl_report_.read_ms = gl_view_.read_ms();
            gl_report_.drawn = true;
            shown = heat ? &heatmap_ : &gl_view_.color();
        } catch (const std::runtime_error& e) {
            // Said once, in the panel and on stderr; the CPU frame is shown instead.
            gl_report_.error = std::string("no OpenGL view: ") + e.what();
            if (!options_.quiet) std::fprintf(stderr, "rendu: %s\n", gl_report_.error.c_str());
        }
    }
    if (settings_.view == ViewMode::Overdraw && shown != &heatmap_) {
        overdraw_heat(*shown, overdraw_heat_);
        shown = &overdraw_heat_;
    }
    presenter_.upload(*shown);
    report_.upload_ms = presenter_.upload_ms();
}

// The CPU frame on screen against the converged image of the same scene, camera and settings at its size.
void Viewer::measure_frame_error() {
    ErrorMeasurement m;
    m.width = frame_.width();
    m.height = frame_.height();
    m.render = renders_;
    try {
        m.grid = ground_truth_grid_for(m.width, m.height);
        const ConvergedImage truth = render_converged(scene_, camera_, settings_, m.width, m.height, m.grid);
        m.error = measure_error(frame_.color, truth.color);
        m.truth_ms = truth.ms;
        m.measured = true;
    } catch (const InputError& e) {
        m.why_not = std::string("no ground truth: ") + e.what();
    } catch (const std::bad_alloc&) {
        m.why_not = "no ground truth: not enough memory for " + std::to_string(m.grid * m.grid) + " samples per pixel";
    }
    error_measurement_ = m;
}

// [SECTION] the UI

void Viewer::draw_ui(float seconds) {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    // FirstUseEver: a layout remembered in the ini file wins over these first places.
    ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(kSettingsWidth, std::max(200.0f, viewport->Size.y - 16.0f)), ImGuiCond_FirstUseEver);
    if (drawn_frames_ == 0) ImGui::SetNextWindowFocus();
    const bool settings_open = ImGui::Begin("rendu");
    // Where the panels are this frame, so that a fitted 2D frame sits beside them, and follows when they move or fold.
    panel_rects_.clear();
    const auto note_panel = [&] {
        const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
        panel_rects_.push_back({{pos.x, pos.y}, {pos.x + size.x, pos.y + size.y}});
    };
    note_panel();
    if (settings_open) {
        ImGui::PushItemWidth(-150.0f);  // room for the labels right of the sliders
        warnings_panel(scene_.model.warnings);
        if (ImGui::CollapsingHeader("File", ImGuiTreeNodeFlags_DefaultOpen)) handle(file_panel(file_state_, scene_));
        if (ImGui::CollapsingHeader("Handout")) handle(handout_panel());
        // Each panel says whether it changed something the frame depends on.
        bool changed = false;
        if (ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) changed |= camera_panel(camera_, home_camera_, scene_.model);
        if (ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen)) changed |= shading_panel(settings_);
        if (ImGui::CollapsingHeader("Lighting")) changed |= lighting_panel(settings_);
        if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
            changed |= view_source_panel(display_, gl_report_);
            changed |= view_panel(settings_, display_);
        }
        if (ImGui::CollapsingHeader("Pipeline")) changed |= pipeline_panel(settings_, camera_, display_);
        if (changed) dirty_ = true;
        ImGui::PopItemWidth();
    }
    ImGui::End();
    // Stats in a window of their own, top right, so that the frame rate stays in sight whatever the panel shows.
    ImGui::SetNextWindowPos(ImVec2(viewport->Size.x - kStatsWidth - 8.0f, 8.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(kStatsWidth, 0.0f), ImGuiCond_FirstUseEver);
    const bool stats_open = ImGui::Begin("Stats", nullptr, ImGuiWindowFlags_NoFocusOnAppearing);
    note_panel();
    if (stats_open && stats_panel(report_, history_, error_measurement_)) measure_frame_error();
    ImGui::End();
    bresenham_step_window(display_.show_bresenham_steps, bresenham_view_, seconds);
    scanline_step_window(display_.show_scanline_steps, scanline_view_, seconds);
}

void Viewer::print_summary() const {
    const int timed = std::max(1, drawn_frames_ - 1);
    const double wall = glfwGetTime() - started_;
    if (options_.print_stats) {
        // stdout, one "key value" line each, for scripts (tests/viewer/viewer_smoke.sh).
        const char* source = display_.view_source == ViewSource::Gl ? "gl" : display_.view_source == ViewSource::Diff ? "diff" : "cpu";
        std::printf("frames %d renders %d wall_s %.3f fps %.2f frame_ms %.3f render_ms %.3f size %dx%d view %s\n", drawn_frames_, renders_,
                    wall, drawn_frames_ > 1 ? 1000.0 * timed / frame_ms_total_ : 0.0, frame_ms_total_ / timed,
                    render_ms_sum_ / std::max(1, renders_), frame_.width(), frame_.height(), source);
        const ErrorMeasurement& m = error_measurement_;
        if (m.measured)
            std::printf("truth_error rmse %.5f psnr_db %.2f max_abs %.3f pct_over_2 %.3f grid %d size %dx%d truth_ms %.1f\n", m.error.rmse,
                        std::isinf(m.error.psnr_db) ? 999.0 : m.error.psnr_db, m.error.max_abs, m.error.pct_over_2, m.grid, m.width, m.height,
                        m.truth_ms);
        const FrameDiff& d = gl_report_.diff;
        if (gl_report_.drawn && d.valid)
            std::printf("gl_diff max %d rmse %.5f psnr_db %.2f differing %ld beyond_one %ld coverage_mismatch %ld pixels %ld gl_draw_ms %.3f\n",
                        d.max_diff, d.rmse, std::isinf(d.psnr_db) ? 999.0 : d.psnr_db, d.differing, d.beyond_one, d.coverage_mismatch,
                        d.pixels, gl_report_.draw_ms);
        else if (!gl_report_.error.empty())
            std::printf("gl_diff none (%s)\n", gl_report_.error.c_str());
        std::fflush(stdout);
    }
    if (options_.quiet) return;
    std::fprintf(stderr, "rendu: viewer drew %d frames in %.2f s (%.1f fps), %.2f ms per frame; %d renders, render_frame %.2f ms each; "
                         "CPU frame %d x %d; %s\n",
                 drawn_frames_, wall, drawn_frames_ > 1 ? 1000.0 * timed / frame_ms_total_ : 0.0, frame_ms_total_ / timed, renders_,
                 render_ms_sum_ / std::max(1, renders_), frame_.width(), frame_.height(), gl_description().c_str());
    const glm::vec3 eye = eye_position(camera_);
    std::fprintf(stderr, "rendu: camera azimuth %.2f elevation %.2f distance %.4f target (%.4f, %.4f, %.4f) eye (%.4f, %.4f, %.4f)\n",
                 static_cast<double>(camera_.azimuth_deg), static_cast<double>(camera_.elevation_deg),
                 static_cast<double>(camera_.distance), static_cast<double>(camera_.target.x), static_cast<double>(camera_.target.y),
                 static_cast<double>(camera_.target.z), static_cast<double>(eye.x), static_cast<double>(eye.y),
                 static_cast<double>(eye.z));
}

}  // namespace

bool display_available() {
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
        const char* value = std::getenv(name);
        if (value && *value) return true;
    }
    return false;
}

ViewerOutcome run_viewer(const Options& options, Scene scene, const ViewerHooks& hooks) {
    g_glfw_error.clear();
    GlfwLibrary glfw;
    if (!glfw.ok) return {false, "GLFW could not start: " + g_glfw_error};
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    const auto [width, height] = options.window.value_or(std::pair{kDefaultWindowWidth, kDefaultWindowHeight});
    WindowPtr window(glfwCreateWindow(width, height, "rendu", nullptr, nullptr));
    if (!window) return {false, "no OpenGL 3.3 core window: " + g_glfw_error};
    glfwMakeContextCurrent(window.get());

    // The viewer installs its callbacks first; ImGui's backend then chains to them.
    Viewer viewer(window.get(), options, std::move(scene), hooks);
    ImGuiSession imgui(window.get(), layout_file(options));
    if (!imgui.renderer) return {false, "Dear ImGui could not start its OpenGL 3 backend"};
    std::string error;
    if (!viewer.start(error)) return {false, error};
    viewer.run();
    viewer.print_summary();
    return {true, {}};
}

}  // namespace app::viewer
