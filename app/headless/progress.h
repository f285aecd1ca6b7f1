// Progress of a long --frames run on stderr: frames done, frames per second and the time left, once the run has taken
// a second. On a terminal one line updates in place; into a file or a pipe, a line at every tenth of the run.
#pragma once

#include <optional>
#include <string>

namespace app {

class Progress {
public:
    Progress(int total, bool terminal) : total_(total), terminal_(terminal) {}

    // The text to print when `done` frames are finished `seconds` into the run, or nothing. The caller keeps the
    // clock, so the rule can be tested without one.
    std::optional<std::string> frame_done(int done, double seconds);

private:
    int total_;
    bool terminal_;
    int last_tenth_ = 0;
};

}  // namespace app
