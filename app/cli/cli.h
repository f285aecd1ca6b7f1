// The command line: parse_cli() turns argv into Options or throws UsageError (exit 2); --help prints and exits 0.
#pragma once

#include "app/cli/frame_output.h"
#include "app/cli/render_overrides.h"
#include "app/io/image_io.h"

#include <optional>
#include <string>
#include <vector>

namespace app {

// What the viewer shows: the CPU frame, the OpenGL reference drawing of the same scene, or their difference.
enum class ViewSource { Cpu, Gl, Diff };

struct Options {
    std::string input;                  // scene (.json) or model file; empty = the built-in default scene
    int frames = 0;                     // 0 = interactive viewer
    std::string out;                    // a file, a folder, a frame pattern or "-" (frame_output.h says which)
    std::optional<std::pair<int, int>> frame_range;  // --frame-range A:B: only frames [A, B) of the N-frame orbit
    bool trace = false;
    std::vector<std::pair<int, int>> trace_pixels;  // --trace-pixel X,Y: the fragments to trace
    std::string depth_out;              // also save the z-buffer there
    bool aov_png = false;               // beside each --aov buffer's EXR file, a 16-bit PNG to look at
    DepthView depth_mapping = DepthView::Linear;
    PpmEncoding ppm = PpmEncoding::Ascii;
    PngCompression png_compression = PngCompression::Fast;
    std::optional<std::pair<int, int>> size;
    bool quiet = false;
    std::string export_gltf;            // write the scene's model as glTF (.glb or .gltf) there, and render nothing
    std::vector<std::string> data_dirs; // --data: where a scene's relative files are looked up after its own folder
    RenderOverrides render;
    // The viewer's own options (only without --frames).
    std::string screenshot;             // save the window (panels included) there when the viewer closes
    int quit_after = 0;                 // close the viewer after N frames; 0 = when the user closes it
    std::string replay;                 // input replay script (docs/viewer.md)
    bool vsync = true;
    float scale = 1.0f;                 // resolution scale: CPU frame = window framebuffer size times this
    std::optional<std::pair<int, int>> window;  // window size; default 1280x720
    ViewSource view_source = ViewSource::Cpu;
    bool print_stats = false;           // on close, print frame and CPU-vs-GL statistics on stdout
    bool continuous = false;            // render every frame, not only when something changed (to measure fps)

    bool out_is_stdout() const { return out == "-"; }
    // The orbit frames that --frames renders: [0, N), or --frame-range's part of it.
    std::pair<int, int> frames_to_render() const { return frame_range.value_or(std::pair{0, frames}); }
    // What --out names for those frames; throws UsageError when it cannot hold them.
    FrameOutput frame_output() const {
        const auto [first, end] = frames_to_render();
        return FrameOutput::of(out, end - first);
    }

    bool has_viewer_options() const {
        return !screenshot.empty() || quit_after > 0 || !replay.empty() || window.has_value() || view_source != ViewSource::Cpu ||
               print_stats || continuous;
    }
};

// "WxH" within 1x1..kMaxImageSide on a side; a UsageError naming `option` otherwise.
std::pair<int, int> parse_size(const std::string& text, const std::string& option = "--size");

// Returns nullopt when --help or --version was printed.
std::optional<Options> parse_cli(int argc, const char* const* argv);

}  // namespace app
