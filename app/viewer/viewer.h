// The interactive viewer: a GLFW window with an OpenGL 3.3 core context that shows render_frame's CPU frame (the
// same function headless mode calls) and Dear ImGui panels over it. The header needs neither GL nor ImGui, so that
// main.cpp can call it; the app injects what the viewer cannot know (how to load a file, how to pick a triangle).
#pragma once

#include "app/cli/cli.h"
#include "app/scene/scene.h"
#include "app/viewer/models/triangle_pick.h"

#include <functional>
#include <optional>
#include <string>

namespace app::viewer {

// Loads a scene or model by path for the File panel and for files dropped on the window; throws InputError.
using SceneLoader = std::function<Scene(const std::string& path)>;
// The triangle under frame pixel `pixel`, for the scanline overlay; frame_size is the CPU frame's size.
using TrianglePicker = std::function<std::optional<PickedTriangle>(const Scene& scene, const CameraSettings& camera,
                                                                   const RenderSettings& settings, const glm::ivec2& frame_size,
                                                                   const glm::ivec2& pixel)>;

struct ViewerHooks {
    SceneLoader load_scene;           // empty: opening files is disabled
    TrianglePicker pick_triangle;     // empty: the scene's 2D triangles (pick_2d_triangle)
};

struct ViewerOutcome {
    bool opened = false;              // false: no window could be opened, nothing was drawn
    std::string why_not;
};

// True when the environment names a display server (DISPLAY or WAYLAND_DISPLAY); GLFW may still fail to open it.
bool display_available();

// Opens the window and runs until the user closes it (or --quit-after frames have been drawn). Bad input met on the way
// (a replay script, a screenshot that cannot be written) throws InputError after the window is closed.
ViewerOutcome run_viewer(const Options& options, Scene scene, const ViewerHooks& hooks);

}  // namespace app::viewer
