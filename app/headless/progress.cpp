#include "app/headless/progress.h"

#include <cstdio>

namespace app {

std::optional<std::string> Progress::frame_done(int done, double seconds) {
    if (total_ < 2 || seconds < 1.0) return std::nullopt;
    const int tenth = done * 10 / total_;
    if (!terminal_ && tenth == last_tenth_) return std::nullopt;
    last_tenth_ = tenth;
    const double fps = done / seconds;
    char line[128];
    std::snprintf(line, sizeof line, "%srendu: frame %d/%d (%d%%), %.1f fps, ETA %.1f s%s", terminal_ ? "\r" : "", done, total_,
                  done * 100 / total_, fps, (total_ - done) / fps, terminal_ && done < total_ ? "   " : "\n");
    return line;
}

}  // namespace app
