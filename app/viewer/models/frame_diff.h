// The CPU frame against the OpenGL reference frame: max channel difference, RMSE, PSNR, differing pixels, coverage
// mismatches, and a heatmap of the per-pixel difference for the viewer's diff view. Pure (no GL), so it is tested.
#pragma once

#include "raster/color.h"
#include "raster/image.h"

#include <cstdint>

namespace app::viewer {

struct FrameDiff {
    bool valid = false;             // false: nothing compared (sizes differ, empty frames)
    long pixels = 0;
    int max_diff = 0;               // the largest |cpu - gl| over the R, G and B channels, 0..255
    double rmse = 0.0;              // over R, G and B of every pixel, in 8-bit steps
    double psnr_db = 0.0;           // 20 log10(255 / rmse); infinite when the frames are equal
    long differing = 0;             // pixels with any channel apart
    long beyond_one = 0;            // pixels with a channel more than one step apart
    long coverage_mismatch = 0;     // pixels drawn (depth < 1) by one side only; -1 when depth was not compared
};

// Compares colours (and coverage, when both depth images are given and sized alike). When `heatmap` is not null it is
// resized to the frames' size and filled with diff_color(per-pixel max channel difference).
FrameDiff compare_frames(const raster::Image<raster::Rgba8>& cpu, const raster::Image<raster::Rgba8>& gl,
                         const raster::Image<float>* cpu_depth, const raster::Image<float>* gl_depth,
                         raster::Image<raster::Rgba8>* heatmap);

// The heatmap's ramp: 0 is black; 1 step is a dim violet that still shows on black, then blue (4), cyan (16),
// yellow (64) and red (255), on a log scale so that rounding noise and real errors are told apart at a glance.
raster::Rgba8 diff_color(int max_channel_difference);

// The overdraw view as the viewer shows it: its red channel counts fragments (1 to 4 would look black), so each count
// gets a colour of the same ramp, count x 32: 1 green, 2 yellow, 4 orange, 8 and more red. 0 stays black.
void overdraw_heat(const raster::Image<raster::Rgba8>& counts, raster::Image<raster::Rgba8>& heat);

}  // namespace app::viewer
