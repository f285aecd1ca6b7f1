// rendu's entry point: the only place that picks exit codes (0 ok, 1 bad input or internal error, 2 usage).
#include "app/cli/cli.h"
#include "app/cli/crash_log.h"
#include "app/cli/input.h"
#include "app/headless/headless.h"
#include "app/report/compare.h"
#include "app/report/report.h"
#include "app/scene/error.h"
#include "raster/error.h"
#ifdef RENDU_HAVE_VIEWER
#include "app/viewer/viewer.h"
#endif

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

namespace {

int run_main_job(app::Options options) {
    // The viewer when this build has one and a display answers; otherwise the built-in (or given) scene is rendered
    // headless, and a note says why, so that `rendu` always produces a picture.
    std::string no_viewer = "no viewer in this build";
#ifdef RENDU_HAVE_VIEWER
    no_viewer = "no display (DISPLAY and WAYLAND_DISPLAY are unset)";
    if (app::viewer::display_available()) {
        app::viewer::ViewerHooks hooks;
        // Files opened from the viewer go through the same loading as the command line's SCENE.
        hooks.load_scene = [options](const std::string& path) {
            app::Options with_file = options;
            with_file.input = path;
            with_file.size.reset();
            return app::load_input(with_file);
        };
        // The scanline overlay's triangle: the 3D meshes projected with the viewer's camera, else the 2D triangles.
        hooks.pick_triangle = app::viewer::pick_triangle;
        const auto outcome = app::viewer::run_viewer(options, app::load_input(options), hooks);
        if (outcome.opened) return 0;
        no_viewer = outcome.why_not;
    }
#endif
    // A screenshot or a replay was asked of the viewer: a headless picture would silently answer another question.
    if (options.has_viewer_options()) throw app::InputError("cannot open the viewer: " + no_viewer);
    options.frames = 1;
    options.out = "rendu-out.png";
    const auto written = app::run_headless(options);
    if (!options.quiet)
        std::fprintf(stderr, "rendu: %s; rendered the %s scene headless to %s\n", no_viewer.c_str(),
                     options.input.empty() ? "built-in" : options.input.c_str(), written.front().c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    app::install_crash_handlers();
    if (const char* kind = std::getenv("RENDU_CRASH_TEST")) app::crash_on_purpose(kind);  // tests/scripts/cli_end_to_end.sh
    // `rendu report` and `rendu compare` have options of their own; a scene file named "report" is still reached as
    // ./report.
    const bool report = argc > 1 && std::string_view(argv[1]) == "report";
    const bool compare = argc > 1 && std::string_view(argv[1]) == "compare";
    try {
        if (report) return app::run_report(argc - 1, argv + 1);
        if (compare) return app::run_compare(argc - 1, argv + 1);
        const auto options = app::parse_cli(argc, argv);
        if (!options) return 0;
        if (!options->export_gltf.empty()) {
            for (const std::string& w : app::export_scene_gltf(*options))
                if (!options->quiet) std::fprintf(stderr, "rendu: %s: %s\n", options->export_gltf.c_str(), w.c_str());
            return 0;
        }
        if (options->frames == 0) return run_main_job(*options);
        app::run_headless(*options);
        return 0;
    } catch (const app::UsageError& e) {
        std::fprintf(stderr, "rendu: %s (see rendu %s--help)\n", e.what(), report ? "report " : compare ? "compare " : "");
        return 2;
    } catch (const app::InputError& e) {
        std::fprintf(stderr, "rendu: %s\n", e.what());
        return 1;
    } catch (const raster::ContractError& e) {
        const std::string log = app::write_stack_log(e.frames(), e.frame_count(), e.what());
        std::fprintf(stderr, "rendu: internal error: %s (stack trace in %s)\n", e.what(), log.c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rendu: internal error: %s\n", e.what());
        return 1;
    }
}
