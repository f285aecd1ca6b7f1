// As the handout's code does with backtrace_log.txt: a crash (a fatal signal) or an internal error writes the call
// stack to a log file and prints its path on stderr.
#pragma once

#include <string>

namespace app {

void install_crash_handlers();
// Writes the frames (from raster::ContractError, say) to a new log file and returns its path, or "" on failure.
std::string write_stack_log(const void* const* frames, int count, const std::string& what);
// For the end-to-end tests (RENDU_CRASH_TEST=stack-overflow|segv|abort): crashes that way, through the handlers.
void crash_on_purpose(const std::string& kind);

}  // namespace app
