// Checks on viewer screenshots for the viewer's ctest scripts (tests/viewer/viewer_smoke.sh):
//   check_screenshot shows-scene SHOT.png                  the default scene's frame and the ImGui panels both show
//   check_screenshot differ A.png B.png X0 Y0 X1 Y1 MIN     at least MIN pixels differ inside the rectangle
//   check_screenshot size SHOT.png W H                     the picture is W x H
//   check_screenshot mostly-black SHOT.png X0 Y0 X1 Y1 P    at most P percent of the rectangle's pixels are not black
// Prints what it counted; exits 0 when the check holds, 1 when it does not, 2 on bad arguments.
#include "app/io/image_io.h"
#include "app/scene/default_scene.h"
#include "app/scene/error.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using Rgb = std::array<int, 3>;

Rgb pixel(const app::Rgb8Image& image, int x, int y) {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) * 3;
    return {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}

bool near(const Rgb& a, const Rgb& b, int tolerance) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(a[static_cast<std::size_t>(c)] - b[static_cast<std::size_t>(c)]) > tolerance) return false;
    return true;
}

Rgb default_background() {
    const raster::Rgba8 c = raster::to_rgba8(app::default_scene().background);
    return {c.r, c.g, c.b};
}

// ImGui's default dark style: the focused window's title bar (TitleBgActive 0.16, 0.29, 0.48) and the viewer's margin
// around a fitted 2D canvas (0.11, 0.11, 0.12).
constexpr Rgb kTitleBarActive{41, 74, 122};
constexpr Rgb kMargin{28, 28, 31};
// The settings panel is 440 window pixels wide at x = 8 and the stats window about 200 high at the top right; the
// frame is looked at right of the one and below the other.
constexpr int kPanelRight = 460, kStatsBottom = 240;

int shows_scene(const app::Rgb8Image& shot, const Rgb& background) {
    long title = 0, scene = 0, backdrop = 0, looked = 0;
    for (int y = 0; y < shot.height; ++y)
        for (int x = 0; x < shot.width; ++x) {
            const Rgb p = pixel(shot, x, y);
            if (near(p, kTitleBarActive, 2)) ++title;
            if (x < kPanelRight || y < kStatsBottom) continue;
            ++looked;
            if (near(p, background, 1)) ++backdrop;
            else if (!near(p, kMargin, 1)) ++scene;
        }
    std::printf("title bar pixels %ld; right of the panel, below the stats: %ld pixels, %ld background, %ld drawn by the scene\n", title, looked,
                backdrop, scene);
    const bool ok = title >= 1000 && scene >= looked / 100 && backdrop >= looked / 100;
    if (!ok) std::printf("FAIL: expected >= 1000 title bar pixels and >= 1%% background and scene pixels each\n");
    return ok ? 0 : 1;
}

int differ(const app::Rgb8Image& a, const app::Rgb8Image& b, int x0, int y0, int x1, int y1, long minimum) {
    if (a.width != b.width || a.height != b.height) {
        std::printf("FAIL: sizes differ, %d x %d and %d x %d\n", a.width, a.height, b.width, b.height);
        return 1;
    }
    long changed = 0;
    for (int y = std::max(0, y0); y < std::min(a.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(a.width, x1); ++x)
            if (!near(pixel(a, x, y), pixel(b, x, y), 0)) ++changed;
    std::printf("%ld pixels differ in [%d, %d) x [%d, %d)\n", changed, x0, x1, y0, y1);
    if (changed < minimum) std::printf("FAIL: expected at least %ld\n", minimum);
    return changed >= minimum ? 0 : 1;
}

// The diff view's heatmap: black where the CPU and GL frames agree. "Not black" is any channel above 2, so every
// heatmap colour (one step's violet included) counts, and so do the overlays drawn over the frame (the axes).
int mostly_black(const app::Rgb8Image& shot, int x0, int y0, int x1, int y1, double max_percent) {
    long lit = 0, looked = 0;
    for (int y = std::max(0, y0); y < std::min(shot.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(shot.width, x1); ++x) {
            ++looked;
            if (!near(pixel(shot, x, y), {0, 0, 0}, 2)) ++lit;
        }
    const double percent = looked > 0 ? 100.0 * static_cast<double>(lit) / static_cast<double>(looked) : 100.0;
    std::printf("%ld of %ld pixels are not black (%.3f%%) in [%d, %d) x [%d, %d)\n", lit, looked, percent, x0, x1, y0, y1);
    if (percent > max_percent) std::printf("FAIL: expected at most %.3f%%\n", max_percent);
    return percent <= max_percent ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const std::string command = argc > 1 ? argv[1] : "";
        if (command == "shows-scene" && argc == 3) return shows_scene(app::read_image(argv[2]), default_background());
        if (command == "differ" && argc == 9)
            return differ(app::read_image(argv[2]), app::read_image(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]), std::atoi(argv[6]),
                          std::atoi(argv[7]), std::atol(argv[8]));
        if (command == "mostly-black" && argc == 8)
            return mostly_black(app::read_image(argv[2]), std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]), std::atoi(argv[6]),
                                std::atof(argv[7]));
        if (command == "size" && argc == 5) {
            const app::Rgb8Image shot = app::read_image(argv[2]);
            std::printf("%d x %d\n", shot.width, shot.height);
            return shot.width == std::atoi(argv[3]) && shot.height == std::atoi(argv[4]) ? 0 : 1;
        }
        std::fprintf(stderr, "usage: check_screenshot shows-scene SHOT | differ A B X0 Y0 X1 Y1 MIN | size SHOT W H | "
                             "mostly-black SHOT X0 Y0 X1 Y1 PERCENT\n");
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "check_screenshot: %s\n", e.what());
        return 2;
    }
}
