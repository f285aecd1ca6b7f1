// OpenEXR files of 32-bit channels, float or unsigned int, through libopenexr: what --aov writes (docs/aov.md). One
// scan-line part, ZIP compressed (lossless), written whole or not at all as image_io's files are.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace app {

// One channel of a width x height image: the value of pixel (x, y) is at base + (x + width y) * stride bytes.
struct ExrChannel {
    enum class Type { Float, Uint };
    std::string name;
    Type type = Type::Float;
    const void* base = nullptr;
    std::size_t stride = 4;
};

std::vector<std::uint8_t> encode_exr(int width, int height, std::span<const ExrChannel> channels);
// Throws InputError naming the path.
void write_exr(const std::filesystem::path& path, int width, int height, std::span<const ExrChannel> channels);

// What read_exr gives back: each channel as float or as uint32, row-major, top row first.
struct ExrImage {
    int width = 0, height = 0;
    std::map<std::string, std::vector<float>> floats;
    std::map<std::string, std::vector<std::uint32_t>> uints;
};
// Throws InputError naming the path for a missing or malformed file, or one with a channel of 16-bit floats.
ExrImage read_exr(const std::filesystem::path& path);

}  // namespace app
