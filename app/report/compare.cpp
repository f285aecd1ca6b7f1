#include "app/report/compare.h"

#include "app/cli/cli_choices.h"
#include "app/io/file_extension.h"
#include "app/io/image_io.h"
#include "app/scene/error.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

namespace app {
namespace fs = std::filesystem;

namespace {

constexpr const char* kCompareDescription =
    "Compare two images, or two folders of frames matched by file name, as a screenshot test: one line a pair with\n"
    "the largest channel difference, RMSE and PSNR (8-bit steps), the percent of pixels off and SSIM, then a summary.\n"
    "A pixel is off when a channel differs by more than --threshold steps. The criteria given (--max-pct, --max-rmse,\n"
    "--min-ssim) must all hold; with none, no pixel may be off. Exit status as diff's: 0 within tolerance, 1 different,\n"
    "2 trouble (a missing or unreadable file, sizes that differ, a frame on one side only, a bad option).\n\n"
    "  rendu compare expected.png actual.png\n"
    "  rendu compare golden/ frames/ --threshold 2 --max-pct 0.1 --heat diffs/ --junit compare.xml\n";

// The image files of a folder that read_image reads, by name.
std::map<std::string, fs::path> images_in(const fs::path& folder) {
    std::map<std::string, fs::path> images;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (!entry.is_regular_file()) continue;
        const std::string ext = lower_extension(entry.path());
        if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".ppm") images[entry.path().filename().string()] = entry.path();
    }
    return images;
}

std::string figures_of(const ComparedPair& p) {
    char psnr[32] = "inf";
    if (!std::isinf(p.error.psnr_db)) std::snprintf(psnr, sizeof psnr, "%.2f", p.error.psnr_db);
    char text[160];
    std::snprintf(text, sizeof text, "max %g, rmse %.4g, PSNR %s dB, %.4g%% off, SSIM %.6f", p.error.max_abs, p.error.rmse, psnr,
                  p.pct_off, p.ssim);
    return text;
}

std::string status_of(const ComparedPair& p) { return !p.trouble.empty() ? "trouble" : p.passed ? "ok" : "different"; }

nlohmann::json json_of(const ComparedPair& p) {
    nlohmann::json j{{"name", p.name}, {"expected", p.expected}, {"actual", p.actual}, {"status", status_of(p)}};
    if (!p.trouble.empty()) {
        j["trouble"] = p.trouble;
        return j;
    }
    j["max_abs"] = p.error.max_abs;
    j["rmse"] = p.error.rmse;
    j["psnr_db"] = std::isinf(p.error.psnr_db) ? nlohmann::json(nullptr) : nlohmann::json(p.error.psnr_db);  // JSON has no infinity
    j["pct_off"] = p.pct_off;
    j["ssim"] = p.ssim;
    return j;
}

std::string xml_escaped(const std::string& s) {
    std::string out;
    for (const char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

// JUnit XML as GitLab, Jenkins and GitHub's test reporters read it: one test case a pair, a failure for a pair that
// differs, an error for one in trouble.
std::string junit_of(const std::vector<ComparedPair>& pairs, const std::vector<double>& seconds) {
    int failures = 0, errors = 0;
    for (const ComparedPair& p : pairs) {
        errors += !p.trouble.empty();
        failures += p.trouble.empty() && !p.passed;
    }
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<testsuites tests=\"" << pairs.size() << "\" failures=\"" << failures << "\" errors=\"" << errors << "\">\n"
        << "  <testsuite name=\"rendu compare\" tests=\"" << pairs.size() << "\" failures=\"" << failures << "\" errors=\"" << errors << "\">\n";
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const ComparedPair& p = pairs[i];
        out << "    <testcase classname=\"rendu.compare\" name=\"" << xml_escaped(p.name) << "\" time=\"" << seconds[i] << "\"";
        if (!p.trouble.empty()) out << ">\n      <error message=\"" << xml_escaped(p.trouble) << "\"/>\n    </testcase>\n";
        else if (!p.passed) out << ">\n      <failure message=\"" << xml_escaped(figures_of(p)) << "\"/>\n    </testcase>\n";
        else out << "/>\n";
    }
    out << "  </testsuite>\n</testsuites>\n";
    return out.str();
}

}  // namespace

bool CompareTolerance::passes(double pct_off, double rmse, double ssim_value) const {
    const bool any = max_pct || max_rmse || min_ssim;
    if (!any) return pct_off == 0.0;
    return (!max_pct || pct_off <= *max_pct) && (!max_rmse || rmse <= *max_rmse) && (!min_ssim || ssim_value >= *min_ssim);
}

ComparedPair compare_files(const std::string& name, const std::string& expected, const std::string& actual,
                           const CompareTolerance& tolerance, const std::string& heat_dir) {
    ComparedPair p{name, expected, actual, {}, {}, 0.0, 1.0, false};
    Rgb8Image want, got;
    try {
        want = read_image(expected);
        got = read_image(actual);
    } catch (const InputError& e) {
        p.trouble = e.what();
        return p;
    }
    if (want.width != got.width || want.height != got.height) {
        p.trouble = actual + ": " + std::to_string(got.width) + "x" + std::to_string(got.height) + ", but " + expected + " is " +
                    std::to_string(want.width) + "x" + std::to_string(want.height);
        return p;
    }
    StepImage truth(want.width, want.height);
    raster::Image<raster::Rgba8> image(got.width, got.height);
    for (std::size_t i = 0; i < image.size(); ++i) {
        truth.data()[i] = {want.rgb[3 * i], want.rgb[3 * i + 1], want.rgb[3 * i + 2]};
        image.data()[i] = {got.rgb[3 * i], got.rgb[3 * i + 1], got.rgb[3 * i + 2], 255};
    }
    p.error = measure_error(image, truth);
    const raster::Image<float> steps = error_per_pixel(image, truth);
    p.pct_off = percent_over(steps, tolerance.threshold);
    p.ssim = p.error.max_abs == 0.0 ? 1.0 : ssim(image, truth);
    p.passed = tolerance.passes(p.pct_off, p.error.rmse, p.ssim);
    if (!p.passed && !heat_dir.empty()) write_image(fs::path(heat_dir) / (fs::path(name).stem().string() + ".png"), heat_map(steps));
    return p;
}

namespace {

int compare(int argc, const char* const* argv) {
    std::string expected, actual, heat_dir, junit;
    CompareTolerance tolerance;
    double max_pct = 0.0, max_rmse = 0.0, min_ssim = 0.0;
    bool json = false, quiet = false;
    CLI::App cli(kCompareDescription, "rendu compare");
    cli.add_option("expected", expected, "The reference image, or folder of images")->required();
    cli.add_option("actual", actual, "The image or folder to check against it")->required();
    cli.add_option("--threshold", tolerance.threshold, "Steps (0-255) a channel may differ by before its pixel is off (default 0)")
        ->check(CLI::Range(0.0f, 255.0f));
    cli.add_option("--max-pct", max_pct, "Percent of pixels that may be off")->check(CLI::Range(0.0, 100.0));
    cli.add_option("--max-rmse", max_rmse, "Largest RMSE allowed, in 8-bit steps")->check(CLI::NonNegativeNumber);
    cli.add_option("--min-ssim", min_ssim, "Smallest SSIM allowed (-1 to 1; 1 is equal)")->check(CLI::Range(-1.0, 1.0));
    cli.add_option("--heat", heat_dir, "Write a heat map of each pair that differs into this folder (created), as NAME.png");
    cli.add_flag("--json", json, "One JSON object a line, for each pair, then a summary, instead of text");
    cli.add_option("--junit", junit, "Write a JUnit XML report to this file, for CI test reporters");
    cli.add_flag("-q,--quiet", quiet, "Print only the pairs not within tolerance, and the summary");
    if (!parse_subcommand(cli, argc, argv)) return 0;
    if (cli.count("--max-pct")) tolerance.max_pct = max_pct;
    if (cli.count("--max-rmse")) tolerance.max_rmse = max_rmse;
    if (cli.count("--min-ssim")) tolerance.min_ssim = min_ssim;
    if (!heat_dir.empty()) {
        std::error_code ec;
        fs::create_directories(heat_dir, ec);
        if (ec || !fs::is_directory(heat_dir)) throw UsageError("--heat " + heat_dir + ": cannot create the folder");
    }

    // The pairs: two files, or the images of two folders by name (one on one side only is trouble).
    std::vector<ComparedPair> pairs;
    std::vector<double> seconds;
    const auto add = [&](const std::string& name, const fs::path& e, const fs::path& a) {
        const auto start = std::chrono::steady_clock::now();
        pairs.push_back(compare_files(name, e.string(), a.string(), tolerance, heat_dir));
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    };
    const auto trouble = [&](const std::string& name, const std::string& why) {
        pairs.push_back(ComparedPair{name, expected, actual, why, {}, 0.0, 1.0, false});
        seconds.push_back(0.0);
    };
    std::error_code ec;
    const bool expected_folder = fs::is_directory(expected, ec), actual_folder = fs::is_directory(actual, ec);
    if (!fs::exists(expected, ec)) trouble(fs::path(expected).filename().string(), expected + ": no such file or folder");
    else if (!fs::exists(actual, ec)) trouble(fs::path(actual).filename().string(), actual + ": no such file or folder");
    else if (expected_folder != actual_folder)
        trouble(fs::path(actual).filename().string(), (expected_folder ? expected : actual) + " is a folder and " +
                                                          (expected_folder ? actual : expected) + " a file: compare two of a kind");
    else if (!expected_folder) add(fs::path(actual).filename().string(), expected, actual);
    else {
        const auto want = images_in(expected), got = images_in(actual);
        std::map<std::string, int> names;
        for (const auto& [name, path] : want) names[name] |= 1;
        for (const auto& [name, path] : got) names[name] |= 2;
        if (names.empty()) trouble(fs::path(expected).filename().string(), expected + " and " + actual + ": no .png, .jpg or .ppm image in either");
        for (const auto& [name, sides] : names) {
            if (sides == 3) add(name, want.at(name), got.at(name));
            else if (sides == 1) trouble(name, (fs::path(actual) / name).string() + ": missing (" + (fs::path(expected) / name).string() + " is there)");
            else trouble(name, (fs::path(expected) / name).string() + ": missing (" + (fs::path(actual) / name).string() + " is there)");
        }
    }

    int different = 0, troubled = 0;
    for (const ComparedPair& p : pairs) {
        troubled += !p.trouble.empty();
        different += p.trouble.empty() && !p.passed;
        if (json) std::cout << json_of(p).dump() << '\n';
        else if (!p.trouble.empty()) std::fprintf(stderr, "rendu compare: %s\n", p.trouble.c_str());
        else if (!quiet || !p.passed) std::printf("%s: %s: %s\n", p.name.c_str(), p.passed ? "ok" : "different", figures_of(p).c_str());
    }
    const int within = static_cast<int>(pairs.size()) - different - troubled;
    if (json) {
        std::cout << nlohmann::json{{"summary", {{"pairs", pairs.size()}, {"ok", within}, {"different", different}, {"trouble", troubled}}}}.dump()
                  << '\n';
    } else {
        std::printf("rendu compare: %zu pair%s, %d within tolerance, %d different, %d in trouble\n", pairs.size(), pairs.size() == 1 ? "" : "s",
                    within, different, troubled);
    }
    std::fflush(stdout);
    if (!junit.empty()) {
        const std::string xml = junit_of(pairs, seconds);
        write_file_atomically(junit, xml.data(), xml.size());
    }
    return troubled > 0 ? 2 : different > 0 ? 1 : 0;
}

}  // namespace

int run_compare(int argc, const char* const* argv) {
    try {
        return compare(argc, argv);
    } catch (const InputError& e) {
        // A heat map or a report that cannot be written is trouble too: diff's status 2, not a difference.
        std::fprintf(stderr, "rendu compare: %s\n", e.what());
        return 2;
    }
}

}  // namespace app
