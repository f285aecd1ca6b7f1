// rendu's entry point: the only place that picks exit codes (0 ok, 1 bad input or internal error, 2 usage).
#include "app/cli.h"
#include "app/crash_log.h"
#include "app/error.h"
#include "app/headless.h"
#include "raster/error.h"

#include <cstdio>
#include <cstdlib>
#include <exception>

namespace {

int run_main_job(app::Options options) {
    // The viewer arrives with its own issue; until then, and whenever there is no display, the main job renders the
    // built-in scene headless and says where it went.
    options.frames = 1;
    options.out = "rendu-out.png";
    const auto written = app::run_headless(options);
    if (!options.quiet)
        std::fprintf(stderr, "rendu: no viewer in this build; rendered the %s scene headless to %s\n",
                     options.input.empty() ? "built-in" : options.input.c_str(), written.front().c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    app::install_crash_handlers();
    try {
        const auto options = app::parse_cli(argc, argv);
        if (!options) return 0;
        if (options->frames == 0) return run_main_job(*options);
        app::run_headless(*options);
        return 0;
    } catch (const app::UsageError& e) {
        std::fprintf(stderr, "rendu: %s (see rendu --help)\n", e.what());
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
