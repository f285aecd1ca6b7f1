// The step-by-step windows: Bresenham's line and the scanline fill of a 2D triangle, played one step at a time on a
// zoomed pixel grid. The steps come from the pure models (bresenham_steps.h, scanline_steps.h); these windows only
// draw them and let the user edit the input, step forward and back, or play.
#pragma once

#include "app/viewer/models/bresenham_steps.h"
#include "app/viewer/models/scanline_steps.h"
#include "app/viewer/models/triangle_pick.h"

#include <array>
#include <string>

namespace app::viewer {

// Forward and back through `count` steps, or play them at a given rate. `done` counts the steps taken: 0 is the
// state before the first step, `count` the finished picture.
struct StepPlayer {
    int done = 0;
    bool playing = false;
    float steps_per_second = 4.0f;
    float clock = 0.0f;

    void advance(float seconds, int count);
    // The |< < play > >| row; returns true when `done` changed.
    bool controls(int count);
};

inline StepPlayer fast_player() {
    StepPlayer player;
    player.steps_per_second = 20.0f;
    return player;
}

struct BresenhamStepView {
    glm::ivec2 p0{5, 5}, p1{12, 9};      // the handout's example line
    glm::ivec2 grid{32, 20};             // pixels shown: x in [0, grid.x), y in [0, grid.y)
    StepPlayer player;
    BresenhamTrace trace;
    RawFirstOctantTrace raw;             // the same line through the loop without the symmetry
    bool traced = false;
    bool show_remaining = true;          // outline the pixels still to come
    bool no_symmetry = false;            // play `raw` instead (question 13)
};

struct ScanlineStepView {
    // The handout's example triangle (section 4.1), red, green and blue at its corners.
    std::array<glm::ivec2, 3> p{glm::ivec2{15, 12}, glm::ivec2{2, 17}, glm::ivec2{6, 3}};
    std::array<raster::Color, 3> c{raster::Color{1, 0, 0}, raster::Color{0, 1, 0}, raster::Color{0, 0, 1}};
    // Typed numbers instead of colours (question 20's 0, 1, 2): each rides as the grey (v, v, v), which the table
    // interpolates channel by channel exactly as it would the number alone.
    bool numbers = false;
    std::array<float, 3> values{0.0f, 1.0f, 2.0f};
    int selected_vertex = 0;             // the vertex a click on the grid moves
    std::string source = "the handout's example";
    StepPlayer player = fast_player();
    ScanlineTrace trace;
    bool traced = false;
    std::string error;
};

void bresenham_step_window(bool& open, BresenhamStepView& view, float seconds);
void scanline_step_window(bool& open, ScanlineStepView& view, float seconds);
// Shows `triangle` in the scanline step view, from its first step.
void load_triangle(ScanlineStepView& view, const PickedTriangle& triangle);

}  // namespace app::viewer
