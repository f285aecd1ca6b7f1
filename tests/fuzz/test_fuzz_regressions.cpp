// Every file of tests/fuzz/regressions/TARGET/ through that fuzz target's entry point, in the Release and sanitizer
// trees: an input a fuzzer once crashed on must now end cleanly (refused with an InputError or accepted). The fuzz
// tree replays the same files, the pipeline's too, under libFuzzer's allocation limit (tests/scripts/fuzz.sh).
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" {
int fuzz_obj_one_input(const std::uint8_t*, std::size_t);
int fuzz_gltf_one_input(const std::uint8_t*, std::size_t);
int fuzz_ppm_one_input(const std::uint8_t*, std::size_t);
int fuzz_image_one_input(const std::uint8_t*, std::size_t);
int fuzz_scene_json_one_input(const std::uint8_t*, std::size_t);
int fuzz_replay_one_input(const std::uint8_t*, std::size_t);
int fuzz_cli_values_one_input(const std::uint8_t*, std::size_t);
}

namespace {

struct Target {
    const char* name;
    int (*one_input)(const std::uint8_t*, std::size_t);
};

constexpr Target kTargets[] = {
    {"obj", fuzz_obj_one_input},     {"gltf", fuzz_gltf_one_input},     {"ppm", fuzz_ppm_one_input},
    {"image", fuzz_image_one_input}, {"scene_json", fuzz_scene_json_one_input}, {"replay", fuzz_replay_one_input},
    {"cli_values", fuzz_cli_values_one_input},
};

TEST(FuzzRegressions, EveryFoundInputEndsCleanly) {
    int replayed = 0;
    for (const Target& target : kTargets) {
        const std::filesystem::path dir = std::filesystem::path(RENDU_FUZZ_REGRESSIONS) / target.name;
        if (!std::filesystem::is_directory(dir)) continue;
        for (const auto& entry : std::filesystem::directory_iterator(dir)) {
            SCOPED_TRACE(entry.path().string());
            std::ifstream file(entry.path(), std::ios::binary);
            ASSERT_TRUE(file) << "cannot read";
            const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
            EXPECT_EQ(target.one_input(bytes.data(), bytes.size()), 0);
            ++replayed;
        }
    }
    // Not vacuous: the findings kept so far (PNG chunks declaring 1.7 and 1.8 GB, alone and in a glTF, and a replay
    // frame number of 1e32) are here.
    EXPECT_GE(replayed, 3);
}

}  // namespace
