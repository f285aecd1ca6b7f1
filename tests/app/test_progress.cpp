// The progress rule of --frames, with the clock given: nothing in the first second, a line per tenth into a file, one
// line rewritten in place on a terminal, and the last line with an ETA of zero.
#include "app/headless/progress.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

// What a run of `total` frames prints when frame i (1-based) ends at seconds[i - 1].
std::vector<std::string> lines_of(int total, bool terminal, const std::vector<double>& seconds) {
    app::Progress progress(total, terminal);
    std::vector<std::string> lines;
    for (int done = 1; done <= total; ++done)
        if (const auto line = progress.frame_done(done, seconds[static_cast<std::size_t>(done - 1)])) lines.push_back(*line);
    return lines;
}

}  // namespace

TEST(Progress, NothingInTheFirstSecond) {
    EXPECT_TRUE(lines_of(10, false, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.99}).empty());
    EXPECT_TRUE(lines_of(1, false, {5.0}).empty());  // one frame: nothing to count
}

TEST(Progress, IntoAFileALinePerTenth) {
    std::vector<double> seconds;
    for (int i = 1; i <= 100; ++i) seconds.push_back(0.05 * i);  // 20 fps, the first second ends at frame 20
    const std::vector<std::string> lines = lines_of(100, false, seconds);
    ASSERT_EQ(lines.size(), 9u);  // tenths 2 to 10: the first two tenths end within the first second
    EXPECT_EQ(lines.front(), "rendu: frame 20/100 (20%), 20.0 fps, ETA 4.0 s\n");
    EXPECT_EQ(lines.back(), "rendu: frame 100/100 (100%), 20.0 fps, ETA 0.0 s\n");
}

TEST(Progress, OnATerminalEveryFrameRewritesTheLine) {
    const std::vector<std::string> lines = lines_of(4, true, {0.5, 1.0, 1.5, 2.0});
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0], "\rrendu: frame 2/4 (50%), 2.0 fps, ETA 1.0 s   ");
    EXPECT_EQ(lines[2], "\rrendu: frame 4/4 (100%), 2.0 fps, ETA 0.0 s\n");
}
