#include "app/report/report_plot.h"

#include "app/scene/error.h"

#include <plplot/plplot.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

namespace app {
namespace fs = std::filesystem;
namespace {

// Colour map 0 of the plot: 0 the background, then ink, grid and one colour per scene (cycled past eight).
constexpr double kTextMm = 5.5, kLegendTextMm = 5.0;
constexpr int kBackground = 0, kInk = 1, kGrid = 2, kFirstSceneColor = 3;
constexpr std::array<std::array<int, 3>, 8> kSceneColors{{
    {0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167}, {230, 159, 0}, {86, 180, 233}, {120, 120, 120}, {170, 40, 40}}};
// One marker per variant (cycled past these), all in DejaVu Sans, the cairo device's "sans".
constexpr std::array<const char*, 18> kMarkers{"●", "■", "▲", "◆", "▼", "◀", "○", "□", "△", "◇", "▽", "▷", "★", "☆", "✚", "✖", "◉", "◁"};

int scene_color(std::size_t scene) { return kFirstSceneColor + static_cast<int>(scene % kSceneColors.size()); }
const char* marker(int variant) { return kMarkers[static_cast<std::size_t>(variant) % kMarkers.size()]; }

// PLplot ends the process on a fatal error (plexit); the handler at least says it in rendu's one-line way first.
int on_plplot_exit(const char* message) {
    std::fprintf(stderr, "rendu: error_vs_time.png: PLplot: %s\n", message);
    return 1;
}

bool has_device(const char* wanted) {
    int count = 128;
    std::vector<const char*> menu(static_cast<std::size_t>(count)), names(static_cast<std::size_t>(count));
    const char** menu_ptr = menu.data();
    const char** names_ptr = names.data();
    plgDevs(&menu_ptr, &names_ptr, &count);
    for (int i = 0; i < count; ++i)
        if (names_ptr[i] && std::strcmp(names_ptr[i], wanted) == 0) return true;
    return false;
}

// The visible range of one log axis, in log10 units, padded a little and at least half a decade wide.
std::pair<double, double> log_range(double lo, double hi) {
    double a = std::log10(lo), b = std::log10(hi);
    const double pad = std::max(0.06 * (b - a), 0.5 * std::max(0.0, 0.5 - (b - a)) + 0.04);
    return {a - pad, b + pad};
}

std::string number_label(double v) {
    char text[32];
    std::snprintf(text, sizeof text, v >= 1.0 && v < 1e5 ? "%.0f" : "%g", v);
    return text;
}

// PLplot's own log axis labels only the decades, and a run's times often span less than one: here 1, 2 and 5 times
// each power of ten are labelled and gridded, and PLplot draws the box and its ticks.
void log_axis_labels(bool x_axis, double lo, double hi, double other_lo, double other_hi) {
    const double span = hi - lo;
    for (int e = static_cast<int>(std::floor(lo)) - 1; e <= static_cast<int>(std::ceil(hi)); ++e)
        for (const double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, e), l = std::log10(v);
            if (l < lo || l > hi) continue;
            plcol0(kGrid);
            if (x_axis) pljoin(l, other_lo, l, other_hi);
            else pljoin(other_lo, l, other_hi, l);
            plcol0(kInk);
            const double pos = (l - lo) / span;
            if (x_axis) plmtex("b", 1.6, pos, 0.5, number_label(v).c_str());
            else plmtex("lv", 0.8, pos, 1.0, number_label(v).c_str());
        }
}

}  // namespace

void require_plot_device(const fs::path& png) {
    if (!has_device("pngcairo")) throw InputError(png.string() + ": PLplot has no pngcairo device (install plplot-driver-cairo)");
}

void plot_error_vs_time(const fs::path& png, const ErrorTimePlot& plot, int width, int height) {
    require_plot_device(png);
    double ms_lo = std::numeric_limits<double>::infinity(), ms_hi = 0.0;
    double err_lo = std::numeric_limits<double>::infinity(), err_hi = 0.0;
    bool exact = false;
    for (const ErrorTimeScene& s : plot.scenes)
        for (const ErrorTimePoint& p : s.points) {
            ms_lo = std::min(ms_lo, p.ms);
            ms_hi = std::max(ms_hi, p.ms);
            if (p.rmse > 0.0) err_lo = std::min(err_lo, p.rmse);
            exact |= !(p.rmse > 0.0);
            err_hi = std::max(err_hi, p.rmse);
        }
    if (!(ms_hi > 0.0)) throw InputError(png.string() + ": nothing to plot");
    ms_lo = std::max(ms_lo, 1e-3);
    if (!std::isfinite(err_lo)) err_lo = err_hi = 0.01;
    // An exact image (rmse 0) has no place on a log axis: it sits on the axis's floor.
    const double err_floor = err_lo / 2.0;
    err_lo = err_floor;
    const auto [x0, x1] = log_range(ms_lo, ms_hi);
    const auto [y0, y1] = log_range(err_lo, std::max(err_hi, err_lo * 1.01));

    const fs::path temporary = png.string() + ".tmp" + std::to_string(::getpid());
    plsexit(on_plplot_exit);
    plsdev("pngcairo");
    plsfnam(temporary.c_str());
    plspage(0.0, 0.0, width, height, 0, 0);
    plscolbg(255, 255, 255);
    plinit();
    plscol0(kInk, 20, 20, 20);
    plscol0(kGrid, 225, 225, 225);
    for (std::size_t i = 0; i < kSceneColors.size(); ++i)
        plscol0(scene_color(i), kSceneColors[i][0], kSceneColors[i][1], kSceneColors[i][2]);
    pladv(0);
    // A character height in millimetres: the cairo device's default height, scaled by plschr(0, s), comes out twice
    // as large as asked here.
    plschr(kTextMm, 1.0);
    plvpor(0.08, 0.74, 0.09, 0.93);
    plwind(x0, x1, y0, y1);
    log_axis_labels(true, x0, x1, y0, y1);
    log_axis_labels(false, y0, y1, x0, x1);
    plcol0(kInk);
    plwidth(1.5);
    plbox("bcstl", 0.0, 0, "bcstl", 0.0, 0);
    plmtex("b", 3.4, 0.5, 0.5, "time per frame, median (ms, log scale)");
    plmtex("l", 4.2, 0.5, 0.5, "RMSE against the 64-sample ground truth (8-bit steps, log scale)");
    plmtex("t", 1.5, 0.5, 0.5, plot.title.c_str());
    if (exact) plmtex("b", -1.2, 0.01, 0.0, "rmse 0 is drawn at the bottom edge");

    for (std::size_t s = 0; s < plot.scenes.size(); ++s) {
        const ErrorTimeScene& scene = plot.scenes[s];
        std::vector<const ErrorTimePoint*> front;
        for (const ErrorTimePoint& p : scene.points)
            if (p.on_front) front.push_back(&p);
        std::sort(front.begin(), front.end(), [](const ErrorTimePoint* a, const ErrorTimePoint* b) { return a->ms < b->ms; });
        std::vector<double> fx, fy;
        for (const ErrorTimePoint* p : front) {
            fx.push_back(std::log10(std::max(p->ms, ms_lo)));
            fy.push_back(std::log10(std::max(p->rmse, err_floor)));
        }
        plcol0(scene_color(s));
        plwidth(2.5);
        if (fx.size() > 1) plline(static_cast<PLINT>(fx.size()), fx.data(), fy.data());
        plwidth(1.0);
        for (const ErrorTimePoint& p : scene.points) {
            const double x = std::log10(std::max(p.ms, ms_lo)), y = std::log10(std::max(p.rmse, err_floor));
            plstring(1, &x, &y, marker(p.variant));
        }
    }

    // One legend: the scenes (colour; the line is each one's Pareto front), then the variants (marker shape).
    std::vector<std::string> texts;
    std::vector<PLINT> options, text_colors, line_colors, line_styles, symbol_colors, symbol_numbers, box_colors, box_patterns;
    std::vector<PLFLT> line_widths, symbol_scales, box_scales, box_line_widths;
    std::vector<std::string> symbols;
    const auto entry = [&](const std::string& text, PLINT option, PLINT color, const char* symbol) {
        texts.push_back(text);
        options.push_back(option);
        text_colors.push_back(kInk);
        line_colors.push_back(color);
        line_styles.push_back(1);
        line_widths.push_back(2.5);
        symbol_colors.push_back(color);
        symbol_numbers.push_back(1);
        symbol_scales.push_back(1.0);
        symbols.push_back(symbol);
        box_colors.push_back(kBackground);
        box_patterns.push_back(0);
        box_scales.push_back(0.8);
        box_line_widths.push_back(1.0);
    };
    entry("scenes (line: Pareto front)", PL_LEGEND_NONE, kInk, "");
    for (std::size_t s = 0; s < plot.scenes.size(); ++s) entry(plot.scenes[s].name, PL_LEGEND_LINE, scene_color(s), "");
    entry("", PL_LEGEND_NONE, kInk, "");
    entry("variants (marker)", PL_LEGEND_NONE, kInk, "");
    for (std::size_t v = 0; v < plot.variants.size(); ++v)
        entry(plot.variants[v], PL_LEGEND_SYMBOL, kInk, marker(static_cast<int>(v)));
    std::vector<const char*> text_ptrs, symbol_ptrs;
    for (const std::string& t : texts) text_ptrs.push_back(t.c_str());
    for (const std::string& t : symbols) symbol_ptrs.push_back(t.c_str());
    PLFLT legend_width = 0.0, legend_height = 0.0;
    plschr(kLegendTextMm, 1.0);
    pllegend(&legend_width, &legend_height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.02, 0.0, 0.06, kBackground, kInk, 1, 0, 0,
             static_cast<PLINT>(texts.size()), options.data(), 1.0, 1.0, 1.6, 0.0, text_colors.data(), text_ptrs.data(), box_colors.data(),
             box_patterns.data(), box_scales.data(), box_line_widths.data(), line_colors.data(), line_styles.data(), line_widths.data(),
             symbol_colors.data(), symbol_scales.data(), symbol_numbers.data(), symbol_ptrs.data());
    plend();

    std::error_code ec;
    if (!fs::is_regular_file(temporary, ec) || fs::file_size(temporary, ec) == 0) {
        fs::remove(temporary, ec);
        throw InputError(png.string() + ": PLplot wrote nothing");
    }
    fs::rename(temporary, png, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw InputError(png.string() + ": cannot write: " + ec.message());
    }
}

}  // namespace app
