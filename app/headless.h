// --frames N: render without a window or a GL context (no display needed) and write the frames.
#pragma once

#include "app/cli.h"
#include "app/scene.h"

namespace app {

Scene load_input(const Options& options);
// Returns the paths written.
std::vector<std::string> run_headless(const Options& options);

}  // namespace app
