// The figure of `rendu report`: error against time, log-log, drawn with PLplot's cairo PNG device.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace app {

struct ErrorTimePoint {
    int variant = 0;  // index into ErrorTimePlot::variants: the marker's shape
    double ms = 0.0, rmse = 0.0;
    bool on_front = false;
};

struct ErrorTimeScene {
    std::string name;  // one colour per scene
    std::vector<ErrorTimePoint> points;
};

struct ErrorTimePlot {
    std::vector<std::string> variants;
    std::vector<ErrorTimeScene> scenes;
    std::string title;
};

// Throws InputError naming `png` when PLplot cannot write PNG files (plplot-driver-cairo missing).
void require_plot_device(const std::filesystem::path& png);

// Writes `png` (width x height pixels) whole or not at all: PLplot draws into a temporary file beside it, renamed
// when complete. A zero rmse is drawn at the bottom of the axis, which says so. Throws InputError naming the file.
void plot_error_vs_time(const std::filesystem::path& png, const ErrorTimePlot& plot, int width = 1400, int height = 1000);

}  // namespace app
