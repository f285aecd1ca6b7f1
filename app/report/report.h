// `rendu report`: every cheaper way to draw a scene, timed and measured against the converged image of that scene
// (docs/report.md). The converged image and the error figures are library functions: the viewer's "measure error"
// button calls them too.
#pragma once

#include "app/report/image_error.h"
#include "app/scene/render_settings.h"
#include "app/scene/scene.h"

#include <string>
#include <vector>

namespace app {

// The ground truth's samples per pixel along each axis: 8 x 8 = 64 samples, at the centres of 8 x 8 strata.
inline constexpr int kGroundTruthGrid = 8;

// The settings the ground truth is drawn with: `settings` with Phong per fragment, the half-space rasterizer,
// perspective-correct varyings, trilinear filtering forced on every texture, one sample per (supersampled) pixel and
// the standard depth range. Lighting, culling, colour management and the view mode stay as they are.
RenderSettings converged_settings(RenderSettings settings);

struct ConvergedImage {
    StepImage color;   // width x height, each pixel the mean of grid x grid samples
    int grid = kGroundTruthGrid;
    double ms = 0.0;   // the supersampled render and its resolve
};

// The scene seen by `camera` at width x height, converged: drawn with converged_settings(settings) at grid times the
// width and height, then each grid x grid block averaged (in linear light when settings.srgb). It holds grid^2 times
// the frame's pixels for the time of the call (8 bytes each: 2.5 GB for 1920 x 1080 at grid 8): callers with a large
// frame pick a smaller grid (ground_truth_grid_for). Throws InputError when the supersampled frame would be larger
// than kMaxImageSide on a side.
ConvergedImage render_converged(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, int width,
                                int height, int grid = kGroundTruthGrid);
// The largest grid, at most kGroundTruthGrid, whose supersampled frame of width x height stays within `max_samples`
// pixels and kMaxImageSide on a side; 1 when even grid 2 does not fit.
int ground_truth_grid_for(int width, int height, long long max_samples = 1280LL * 960 * 64);

// One way to draw, as a change from the reference settings (reference_settings).
struct ReportVariant {
    std::string name;      // the CSV's variant column and the heat maps' suffix
    std::string change;    // what it changes, for report.md
    double samples = 1.0;  // samples per pixel of the final image
    int downscale = 1;     // drawn at 1/downscale of the width and height, then upscaled bilinearly to compare
    void (*apply)(RenderSettings&, CameraSettings&) = nullptr;
};

// The reference every variant changes: the scene's settings with Phong per fragment, half-space, perspective-correct,
// each material's own filter, one sample per pixel, standard depth, the shaded view; the camera with its far plane.
RenderSettings reference_settings(RenderSettings scene_settings);
CameraSettings reference_camera(CameraSettings scene_camera);
// default first, then the cheaper and the costlier ways.
const std::vector<ReportVariant>& report_variants();

// For each (time, error) point, whether no other point is at least as fast and at least as accurate and strictly
// better in one of the two: the Pareto front of error against time.
std::vector<bool> pareto_front(const std::vector<double>& ms, const std::vector<double>& error);

// `rendu report ...`, argv[0] being "report". Returns the exit status; throws UsageError and InputError as the main
// command does, before any output file is written.
int run_report(int argc, const char* const* argv);

}  // namespace app
