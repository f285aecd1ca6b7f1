// `rendu compare EXPECTED ACTUAL`: screenshot tests for CI. Two images, or two folders of frames matched by name, are
// measured with the report's error figures (image_error.h) and SSIM, and each pair is within tolerance or not. The
// exit status follows diff's: 0 every pair within tolerance, 1 some pair different, 2 trouble (docs/compare.md).
#pragma once

#include "app/report/image_error.h"

#include <optional>
#include <string>
#include <vector>

namespace app {

// When a pair passes. A pixel is off when one of its channels differs by more than `threshold` steps. The criteria
// given must all hold; with none given, no pixel may be off (exact equality at threshold 0).
struct CompareTolerance {
    float threshold = 0.0f;
    std::optional<double> max_pct, max_rmse, min_ssim;

    bool passes(double pct_off, double rmse, double ssim) const;
};

// One pair's figures; `trouble` is the one-line reason it could not be measured (a missing or unreadable file, sizes
// that differ), and then the figures are unset.
struct ComparedPair {
    std::string name, expected, actual;
    std::string trouble;
    ImageError error;
    double pct_off = 0.0, ssim = 1.0;
    bool passed = false;
};

ComparedPair compare_files(const std::string& name, const std::string& expected, const std::string& actual,
                           const CompareTolerance& tolerance, const std::string& heat_dir);

// Parses the arguments after `compare`, compares, prints, and returns the exit status.
int run_compare(int argc, const char* const* argv);

}  // namespace app
