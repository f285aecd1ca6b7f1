// The viewer's settings panels: free functions over the plain settings structs, each drawing its widgets into the
// current ImGui window and returning true when it changed something (the caller then renders a new frame).
// They hold no state of their own; whatever must outlive a frame lives in the structs passed in.
#pragma once

#include "app/cli/cli.h"
#include "app/report/image_error.h"
#include "app/scene/render_settings.h"
#include "app/scene/scene.h"
#include "app/viewer/models/file_browser.h"
#include "app/viewer/models/frame_diff.h"

#include <array>
#include <string>
#include <vector>

namespace app::viewer {

// Viewer-only display switches: how the CPU frame is shown and which overlays are drawn over it.
struct DisplaySettings {
    float resolution_scale = 1.0f;   // CPU frame size = window framebuffer size times this (3D scenes)
    bool fit_2d_canvas = true;       // a 2D-only scene renders at its own size, zoomed to fit the window
    bool vsync = true;
    bool depth_probe = false;        // depth under the cursor, raw and linearised
    bool scanline_overlay = false;   // spans of the triangle under the cursor
    bool axes = true;                // world axes seen from the camera, bottom-right
    bool show_bresenham_steps = false;
    bool show_scanline_steps = false;
    ViewSource view_source = ViewSource::Cpu;  // the CPU frame, the OpenGL reference, or their difference
    bool continuous = false;         // render every frame, changed or not (to measure fps)
};

// The OpenGL reference's side of the View panel: what the last comparison found.
struct GlCompareReport {
    bool drawn = false;              // the GL view was drawn for the frame on screen
    FrameDiff diff;
    std::string note;                // what GL does not draw as the CPU does
    std::string error;               // why there is no GL view
    double draw_ms = 0.0, read_ms = 0.0;
};

// The last frame times, for the stats graph.
class FrameTimeHistory {
public:
    static constexpr int kSize = 240;
    void push(float ms) {
        values_[static_cast<std::size_t>(next_)] = ms;
        next_ = (next_ + 1) % kSize;
        count_ = count_ < kSize ? count_ + 1 : kSize;
    }
    // Oldest first.
    std::vector<float> ordered() const;
    float average() const;
    float maximum() const;

private:
    std::array<float, kSize> values_{};
    int next_ = 0, count_ = 0;
};

struct FrameReport {
    FrameStats stats;
    int frame_width = 0, frame_height = 0;
    double frame_ms = 0.0;           // the whole loop iteration: render, upload, UI, swap
    double upload_ms = 0.0;          // glTexSubImage2D, CPU side
    double ui_ms = 0.0;              // building the ImGui panels and overlays
    double present_ms = 0.0;         // drawing the frame and the panels with GL, then swapping buffers
    float fps = 0.0f;
    // The CPU frame is rendered only when something changed: when that last happened.
    bool rendered = false;           // this loop iteration rendered a new frame
    int loop_frame = 0, last_render_frame = 0, renders = 0;
    double seconds_since_render = 0.0;
};

// The Stats panel's "measure error": the CPU frame against the converged image of the same view (app/report/report.h).
struct ErrorMeasurement {
    bool measured = false;
    ImageError error;
    int grid = 0, width = 0, height = 0;  // the ground truth's samples per pixel along each axis, and the frame's size
    double truth_ms = 0.0;
    int render = 0;                  // which render was measured (FrameReport::renders): later ones make it stale
    std::string why_not;             // no ground truth for this scene (a 2D canvas, too large a frame)
};

struct FilePanelState {
    std::string open_path;
    std::string frame_path = "rendu-frame.png";
    std::string window_path = "rendu-window.png";
    std::string message;             // the last action's outcome
    bool message_is_error = false;
    bool browsing = false;           // the file picker under the Open field is shown
    FolderListing listing;           // what it shows
};

struct FileRequest {
    enum class Kind { None, Open, SaveFrame, SaveWindow } kind = Kind::None;
    std::string path;
    bool needs_handout_data = false;  // a handout scene that names the handout's own files
};

bool camera_panel(CameraSettings& camera, const CameraSettings& home, const Model& model);
bool lighting_panel(RenderSettings& settings);
bool shading_panel(RenderSettings& settings);
bool view_panel(RenderSettings& settings, DisplaySettings& display);
bool pipeline_panel(RenderSettings& settings, CameraSettings& camera, DisplaySettings& display);
// CPU | OpenGL | diff, and the comparison's figures (max difference, RMSE, PSNR); true when the source changed.
bool view_source_panel(DisplaySettings& display, const GlCompareReport& report);
// True when "Measure error" was pressed: the caller renders the ground truth and fills `measurement`.
bool stats_panel(const FrameReport& report, const FrameTimeHistory& history, const ErrorMeasurement& measurement);
FileRequest file_panel(FilePanelState& state, const Scene& scene);
// The handout's pictures by section (handout_scenes.h); a click asks to open one.
FileRequest handout_panel();
// Loader warnings and the scene summary; nothing when there are no warnings.
void warnings_panel(const std::vector<std::string>& warnings);

const char* shading_name(Shading shading);

}  // namespace app::viewer
