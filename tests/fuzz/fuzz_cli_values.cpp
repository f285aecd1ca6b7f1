// The command line's value parsers (--size, --camera, --light, --frame-range, --trace-pixel, the numbers and the
// choices) through parse_cli itself, so CLI11's splitting and rendu's checks both run. Each line of the input is one
// option: its first byte picks the option, the rest of the line is its value.
#include "app/cli/cli.h"
#include "fuzz_support.h"

#include <cstdio>
#include <fcntl.h>
#include <vector>

namespace {

constexpr const char* kOptions[] = {
    "--frames", "--out", "--frame-range", "--size", "--trace-pixel", "--depth-out", "--depth-map", "--ppm",
    "--compression", "--quit-after", "--vsync", "--scale", "--window", "--view-source", "--shading", "--view",
    "--raster", "--cull", "--threads", "--camera", "--file-camera", "--fov", "--near", "--far", "--light", "--ka",
    "--kd", "--ks", "--shininess", "--fit", "--filter", "--srgb", "--msaa", "--depth", "--trace", "--sample-shading",
    "--infinite-far", "--export-gltf", "--aov", "--aov-png",
};
constexpr std::size_t kOptionCount = sizeof kOptions / sizeof kOptions[0];

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // --help and --version print to stdout; keep the fuzzer's own output readable.
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, 1);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args{"rendu"};
    std::string_view rest = fuzz::as_text(data, size);
    while (!rest.empty() && args.size() < 16) {
        const std::size_t end = std::min(rest.find('\n'), rest.size());
        const std::string_view line = rest.substr(0, end);
        rest.remove_prefix(std::min(end + 1, rest.size()));
        if (line.empty()) continue;
        args.emplace_back(kOptions[static_cast<unsigned char>(line[0]) % kOptionCount]);
        if (line.size() > 1) args.emplace_back(line.substr(1));
    }
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());  // a value with a NUL ends there, as in a real argv
    fuzz::expect_clean([&] { app::parse_cli(static_cast<int>(argv.size()), argv.data()); });
    return 0;
}
