// How far an 8-bit frame is from a converged one (docs/report.md): the figures of `rendu report` and of the viewer's
// "measure error" button, the box filter that turns a supersampled frame into the converged image, the bilinear
// upscale that lets a half-resolution frame be compared, and the heat map of the per-pixel error. No rendering here.
#pragma once

#include "app/io/image_io.h"
#include "raster/color.h"
#include "raster/image.h"

#include <glm/vec3.hpp>

namespace app {

// R, G and B in 8-bit steps, 0..255, not rounded to whole steps: an average of 64 samples lies between byte values,
// and rounding it would count half a step of error that no frame can avoid. The mean of 64 bytes is exact in a float.
using StepImage = raster::Image<glm::vec3>;

// Every figure is over the R, G and B channels, in 8-bit steps (0..255).
struct ImageError {
    double rmse = 0.0;        // sqrt(mean of the squared channel differences)
    double psnr_db = 0.0;     // 20 log10(255 / rmse); +infinity when rmse is 0
    double max_abs = 0.0;     // the largest channel difference
    double pct_over_2 = 0.0;  // percent of pixels with a channel more than 2 steps off
};

// Throws raster::ContractError when the sizes differ or the images are empty.
ImageError measure_error(const raster::Image<raster::Rgba8>& image, const StepImage& truth);

// Per pixel, the largest channel difference in 8-bit steps: what the heat maps show.
raster::Image<float> error_per_pixel(const raster::Image<raster::Rgba8>& image, const StepImage& truth);

// The percent of pixels whose error_per_pixel is above `threshold` steps (measure_error's pct_over_2 at 2).
double percent_over(const raster::Image<float>& error_steps, float threshold);

// The structural similarity index of Wang, Bovik, Sheikh and Simoncelli (2004), the mean over R, G and B of each
// channel's mean SSIM: an 11 x 11 Gaussian window of sigma 1.5, K1 = 0.01, K2 = 0.03, L = 255, as their reference
// code. At the borders the window is cut to the image and its weights renormalised, so that every pixel counts (their
// code and scikit-image leave a 5-pixel border out instead). 1 for equal images; throws as measure_error.
double ssim(const raster::Image<raster::Rgba8>& image, const StepImage& truth);

// How the bytes of a frame are averaged into one pixel.
enum class SampleEncoding {
    Linear,  // the bytes are linear values: average them as they are
    Srgb,    // the bytes are sRGB-encoded (--srgb): decode, average in linear light, encode the mean again
};

// The mean of each factor x factor block of `samples`: the resolve of a supersampled frame whose
// samples sit at the centres of factor x factor strata of each pixel. samples' size must be a multiple of factor.
StepImage box_average(const raster::Image<raster::Rgba8>& samples, int factor,
                               SampleEncoding encoding = SampleEncoding::Linear);

// `image` scaled to width x height by bilinear filtering with pixel centres aligned (a GPU's linear magnification of a
// frame drawn at lower resolution); edges clamp.
raster::Image<raster::Rgba8> upscale_bilinear(const raster::Image<raster::Rgba8>& image, int width, int height);

// The heat map of error_per_pixel: kHeatScaleSteps and above are the brightest colour, 0 the darkest, on a square-root
// scale so that the first few steps (rounding, a texel off) are told apart from black.
inline constexpr float kHeatScaleSteps = 64.0f;
Rgb8Image heat_map(const raster::Image<float>& error_steps);
// The colour map behind it, t in [0, 1]: lightness rises linearly in OKLab from near black to a pale yellow while the
// hue turns from violet through red and orange, so equal steps of t look like equal steps and it reads in grey too.
raster::Rgba8 heat_color(float t);
// A horizontal bar of the colour map, 0 on the left, kHeatScaleSteps on the right, for the report.
Rgb8Image heat_scale_bar(int width, int height);

}  // namespace app
