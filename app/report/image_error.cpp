#include "app/report/image_error.h"

#include "raster/error.h"
#include "raster/texture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace app {
namespace {

void require_same_size(const raster::Image<raster::Rgba8>& image, const StepImage& truth) {
    if (image.width() != truth.width() || image.height() != truth.height() || image.size() == 0)
        throw raster::ContractError("image " + std::to_string(image.width()) + " x " + std::to_string(image.height()) +
                                    " measured against a truth of " + std::to_string(truth.width()) + " x " +
                                    std::to_string(truth.height()));
}

std::array<float, 3> channel_differences(const raster::Rgba8& p, const glm::vec3& t) {
    return {std::abs(static_cast<float>(p.r) - t.r), std::abs(static_cast<float>(p.g) - t.g), std::abs(static_cast<float>(p.b) - t.b)};
}

// OKLab (Ottosson 2020) to linear sRGB.
glm::vec3 oklab_to_linear_srgb(float lightness, float a, float b) {
    const float l = lightness + 0.3963377774f * a + 0.2158037573f * b;
    const float m = lightness - 0.1055613458f * a - 0.0638541728f * b;
    const float s = lightness - 0.0894841775f * a - 1.2914855480f * b;
    const float l3 = l * l * l, m3 = m * m * m, s3 = s * s * s;
    return {4.0767416621f * l3 - 3.3077115913f * m3 + 0.2309699292f * s3, -1.2684380046f * l3 + 2.6097574011f * m3 - 0.3413193965f * s3,
            -0.0041960863f * l3 - 0.7034186147f * m3 + 1.7076147010f * s3};
}

bool in_gamut(const glm::vec3& c) {
    constexpr float slack = 1e-4f;
    return c.r >= -slack && c.g >= -slack && c.b >= -slack && c.r <= 1.0f + slack && c.g <= 1.0f + slack && c.b <= 1.0f + slack;
}

raster::Rgba8 compute_heat_color(float t) {
    constexpr float kPi = 3.14159265358979f;
    const float lightness = 0.14f + 0.82f * t;
    const float hue = (295.0f + 170.0f * t) * kPi / 180.0f;  // violet, magenta, red, orange, yellow
    // The chroma wanted, then as much of it as sRGB can show at this lightness and hue: lightness stays exact.
    float lo = 0.0f, hi = 0.20f;
    if (!in_gamut(oklab_to_linear_srgb(lightness, hi * std::cos(hue), hi * std::sin(hue)))) {
        for (int i = 0; i < 24; ++i) {
            const float mid = 0.5f * (lo + hi);
            (in_gamut(oklab_to_linear_srgb(lightness, mid * std::cos(hue), mid * std::sin(hue))) ? lo : hi) = mid;
        }
        hi = lo;
    }
    const glm::vec3 linear = oklab_to_linear_srgb(lightness, hi * std::cos(hue), hi * std::sin(hue));
    // PNG viewers show bytes as sRGB.
    return raster::to_rgba8({raster::linear_to_srgb(std::clamp(linear.r, 0.0f, 1.0f)), raster::linear_to_srgb(std::clamp(linear.g, 0.0f, 1.0f)),
                             raster::linear_to_srgb(std::clamp(linear.b, 0.0f, 1.0f))});
}

const std::array<raster::Rgba8, 256>& heat_table() {
    static const std::array<raster::Rgba8, 256> table = [] {
        std::array<raster::Rgba8, 256> t{};
        for (std::size_t i = 0; i < t.size(); ++i) t[i] = compute_heat_color(static_cast<float>(i) / 255.0f);
        return t;
    }();
    return table;
}

raster::Rgba8 heat_of_steps(float steps) {
    const float t = std::sqrt(std::clamp(steps / kHeatScaleSteps, 0.0f, 1.0f));
    return heat_table()[static_cast<std::size_t>(std::lround(255.0f * t))];
}

void put(Rgb8Image& image, std::size_t pixel, const raster::Rgba8& c) {
    image.rgb[3 * pixel] = c.r;
    image.rgb[3 * pixel + 1] = c.g;
    image.rgb[3 * pixel + 2] = c.b;
}

}  // namespace

ImageError measure_error(const raster::Image<raster::Rgba8>& image, const StepImage& truth) {
    require_same_size(image, truth);
    double squares = 0.0, worst = 0.0;
    std::size_t over_2 = 0;
    for (std::size_t i = 0; i < image.size(); ++i) {
        float pixel_worst = 0.0f;
        for (const float d : channel_differences(image.data()[i], truth.data()[i])) {
            squares += static_cast<double>(d) * static_cast<double>(d);
            pixel_worst = std::max(pixel_worst, d);
        }
        worst = std::max(worst, static_cast<double>(pixel_worst));
        over_2 += pixel_worst > 2.0f;
    }
    ImageError e;
    e.rmse = std::sqrt(squares / (3.0 * static_cast<double>(image.size())));
    e.psnr_db = e.rmse > 0.0 ? 20.0 * std::log10(255.0 / e.rmse) : std::numeric_limits<double>::infinity();
    e.max_abs = worst;
    e.pct_over_2 = 100.0 * static_cast<double>(over_2) / static_cast<double>(image.size());
    return e;
}

raster::Image<float> error_per_pixel(const raster::Image<raster::Rgba8>& image, const StepImage& truth) {
    require_same_size(image, truth);
    raster::Image<float> out(image.width(), image.height());
    for (std::size_t i = 0; i < image.size(); ++i) {
        const auto d = channel_differences(image.data()[i], truth.data()[i]);
        out.data()[i] = std::max({d[0], d[1], d[2]});
    }
    return out;
}

double percent_over(const raster::Image<float>& error_steps, float threshold) {
    if (error_steps.size() == 0) return 0.0;
    std::size_t over = 0;
    for (std::size_t i = 0; i < error_steps.size(); ++i) over += error_steps.data()[i] > threshold;
    return 100.0 * static_cast<double>(over) / static_cast<double>(error_steps.size());
}

namespace {

// The 11-tap Gaussian of sigma 1.5, and a separable blur with it, its window cut at the borders and renormalised.
constexpr int kSsimRadius = 5;

std::array<double, 2 * kSsimRadius + 1> ssim_weights() {
    std::array<double, 2 * kSsimRadius + 1> w{};
    for (int i = -kSsimRadius; i <= kSsimRadius; ++i) w[static_cast<std::size_t>(i + kSsimRadius)] = std::exp(-0.5 * i * i / (1.5 * 1.5));
    return w;
}

std::vector<double> gaussian_blur(const std::vector<double>& plane, int width, int height) {
    static const auto w = ssim_weights();
    std::vector<double> across(plane.size()), out(plane.size());
    const auto blur_line = [&](const double* in, double* result, int n, int stride) {
        for (int i = 0; i < n; ++i) {
            double sum = 0.0, weight = 0.0;
            for (int k = std::max(-kSsimRadius, -i); k <= std::min(kSsimRadius, n - 1 - i); ++k) {
                const double wk = w[static_cast<std::size_t>(k + kSsimRadius)];
                sum += wk * in[static_cast<std::ptrdiff_t>(i + k) * stride];
                weight += wk;
            }
            result[static_cast<std::ptrdiff_t>(i) * stride] = sum / weight;
        }
    };
    for (int y = 0; y < height; ++y) blur_line(plane.data() + static_cast<std::size_t>(y) * width, across.data() + static_cast<std::size_t>(y) * width, width, 1);
    for (int x = 0; x < width; ++x) blur_line(across.data() + x, out.data() + x, height, width);
    return out;
}

}  // namespace

double ssim(const raster::Image<raster::Rgba8>& image, const StepImage& truth) {
    require_same_size(image, truth);
    const int width = image.width(), height = image.height();
    constexpr double c1 = (0.01 * 255.0) * (0.01 * 255.0), c2 = (0.03 * 255.0) * (0.03 * 255.0);
    double total = 0.0;
    for (int channel = 0; channel < 3; ++channel) {
        std::vector<double> a(image.size()), b(image.size()), aa(image.size()), bb(image.size()), ab(image.size());
        for (std::size_t i = 0; i < image.size(); ++i) {
            const raster::Rgba8& p = image.data()[i];
            a[i] = channel == 0 ? p.r : channel == 1 ? p.g : p.b;
            b[i] = truth.data()[i][channel];
            aa[i] = a[i] * a[i];
            bb[i] = b[i] * b[i];
            ab[i] = a[i] * b[i];
        }
        const std::vector<double> mu_a = gaussian_blur(a, width, height), mu_b = gaussian_blur(b, width, height);
        const std::vector<double> s_aa = gaussian_blur(aa, width, height), s_bb = gaussian_blur(bb, width, height),
                                  s_ab = gaussian_blur(ab, width, height);
        double sum = 0.0;
        for (std::size_t i = 0; i < image.size(); ++i) {
            const double var_a = s_aa[i] - mu_a[i] * mu_a[i], var_b = s_bb[i] - mu_b[i] * mu_b[i];
            const double cov = s_ab[i] - mu_a[i] * mu_b[i];
            sum += (2.0 * mu_a[i] * mu_b[i] + c1) * (2.0 * cov + c2) / ((mu_a[i] * mu_a[i] + mu_b[i] * mu_b[i] + c1) * (var_a + var_b + c2));
        }
        total += sum / static_cast<double>(image.size());
    }
    return total / 3.0;
}

StepImage box_average(const raster::Image<raster::Rgba8>& samples, int factor, SampleEncoding encoding) {
    if (factor < 1 || samples.width() % factor != 0 || samples.height() % factor != 0)
        throw raster::ContractError("box_average: " + std::to_string(samples.width()) + " x " + std::to_string(samples.height()) +
                                    " is not made of " + std::to_string(factor) + " x " + std::to_string(factor) + " blocks");
    static const std::array<float, 256> srgb_decoded = [] {
        std::array<float, 256> t{};
        for (std::size_t i = 0; i < t.size(); ++i) t[i] = raster::srgb_to_linear(static_cast<float>(i) / 255.0f);
        return t;
    }();
    const bool srgb = encoding == SampleEncoding::Srgb;
    const auto value = [&](std::uint8_t byte) { return srgb ? srgb_decoded[byte] : static_cast<float>(byte); };
    StepImage out(samples.width() / factor, samples.height() / factor);
    // Sums of at most 256 bytes of 255 are whole numbers below 2^24, exact in a float, and so is their mean.
    const float per_sample = 1.0f / static_cast<float>(factor * factor);
    for (int y = 0; y < out.height(); ++y) {
        std::span<glm::vec3> row = out.row(y);
        for (int sy = 0; sy < factor; ++sy) {
            const std::span<const raster::Rgba8> in = samples.row(y * factor + sy);
            for (int x = 0; x < out.width(); ++x)
                for (int sx = 0; sx < factor; ++sx) {
                    const raster::Rgba8& p = in[static_cast<std::size_t>(x * factor + sx)];
                    row[static_cast<std::size_t>(x)] += glm::vec3(value(p.r), value(p.g), value(p.b));
                }
        }
        for (glm::vec3& p : row) {
            p *= per_sample;
            if (srgb) p = 255.0f * glm::vec3(raster::linear_to_srgb(p.r), raster::linear_to_srgb(p.g), raster::linear_to_srgb(p.b));
        }
    }
    return out;
}

raster::Image<raster::Rgba8> upscale_bilinear(const raster::Image<raster::Rgba8>& image, int width, int height) {
    if (image.size() == 0) throw raster::ContractError("upscale_bilinear: empty image");
    raster::Image<raster::Rgba8> out(width, height);
    const float sx = static_cast<float>(image.width()) / static_cast<float>(width);
    const float sy = static_cast<float>(image.height()) / static_cast<float>(height);
    for (int y = 0; y < height; ++y) {
        const float fy = std::clamp((static_cast<float>(y) + 0.5f) * sy - 0.5f, 0.0f, static_cast<float>(image.height() - 1));
        const int y0 = static_cast<int>(fy), y1 = std::min(y0 + 1, image.height() - 1);
        const float wy = fy - static_cast<float>(y0);
        for (int x = 0; x < width; ++x) {
            const float fx = std::clamp((static_cast<float>(x) + 0.5f) * sx - 0.5f, 0.0f, static_cast<float>(image.width() - 1));
            const int x0 = static_cast<int>(fx), x1 = std::min(x0 + 1, image.width() - 1);
            const float wx = fx - static_cast<float>(x0);
            const auto at = [&](int px, int py) { return raster::from_rgba8(image.row(py)[static_cast<std::size_t>(px)]); };
            const raster::Color top = at(x0, y0) * (1.0f - wx) + at(x1, y0) * wx;
            const raster::Color bottom = at(x0, y1) * (1.0f - wx) + at(x1, y1) * wx;
            out.row(y)[static_cast<std::size_t>(x)] = raster::to_rgba8(top * (1.0f - wy) + bottom * wy);
        }
    }
    return out;
}

raster::Rgba8 heat_color(float t) { return heat_table()[static_cast<std::size_t>(std::lround(255.0f * std::clamp(t, 0.0f, 1.0f)))]; }

Rgb8Image heat_map(const raster::Image<float>& error_steps) {
    Rgb8Image out{error_steps.width(), error_steps.height(), std::vector<std::uint8_t>(3 * error_steps.size())};
    for (std::size_t i = 0; i < error_steps.size(); ++i) put(out, i, heat_of_steps(error_steps.data()[i]));
    return out;
}

Rgb8Image heat_scale_bar(int width, int height) {
    Rgb8Image out{width, height, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height))};
    for (int x = 0; x < width; ++x) {
        const float steps = kHeatScaleSteps * static_cast<float>(x) / static_cast<float>(std::max(1, width - 1));
        const raster::Rgba8 c = heat_of_steps(steps);
        for (int y = 0; y < height; ++y) put(out, static_cast<std::size_t>(x) + static_cast<std::size_t>(width) * static_cast<std::size_t>(y), c);
    }
    return out;
}

}  // namespace app
