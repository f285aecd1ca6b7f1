// What every fuzz target shares. A target hands the fuzzer's bytes to one reader; the reader may refuse them with the
// project's own error (InputError, or UsageError for the command line), which is the clean outcome. Anything else
// that escapes, a crash, a hang, a sanitizer report or an allocation over libFuzzer's limit is a finding.
#pragma once

#include "app/scene/error.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>

namespace fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// A folder of this process's own for the files a reader needs on disk, removed when the process ends.
inline const std::filesystem::path& scratch_dir() {
    struct Dir {
        std::filesystem::path path = std::filesystem::temp_directory_path() / ("rendu-fuzz-" + std::to_string(::getpid()));
        Dir() { std::filesystem::create_directories(path); }
        ~Dir() {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    };
    static const Dir dir;
    return dir.path;
}

inline std::filesystem::path write_scratch_file(const std::string& name, std::string_view bytes) {
    const std::filesystem::path path = scratch_dir() / name;
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
}

// Runs `read`, accepting the project's refusal of bad input.
template <class Read>
void expect_clean(Read&& read) {
    try {
        read();
    } catch (const app::InputError&) {
    } catch (const app::UsageError&) {
    }
}

}  // namespace fuzz
