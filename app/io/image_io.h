// Image files: PPM (P3 ASCII as in the handout, and P6), PNG through libspng, JPEG through stb; BMP and TGA written
// through stb. Files are written whole or not at
// all: the bytes go to a temporary file in the same folder, which is then renamed over the target.
#pragma once

#include "raster/image.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace app {

enum class PpmEncoding { Ascii, Binary };
// PNG's size against speed (libspng, zlib underneath), measured on a 1280x720 frame of the built-in scene here: Fast,
// zlib level 1 and no row filter, 6 ms and 114 KB; Small, level 9 and the Sub filter, 108 ms and 70 KB (a filter
// chosen per row came out both slower and larger). Both are plain PNGs that every reader opens.
enum class PngCompression { Fast, Small };

struct Rgb8Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // 3 bytes per pixel, row-major, top row first
};

// 16 bits a sample, gray (1 channel) or RGB (3): the --aov-png previews.
struct Image16 {
    int width = 0, height = 0, channels = 1;
    std::vector<std::uint16_t> samples;  // channels per pixel, row-major, top row first
};

Rgb8Image to_rgb8(const raster::ColorImage& image);
Rgb8Image to_rgb8(const raster::Image<raster::Rgba8>& image);
// Into `out`, whose storage is kept when the size does not change: a stream of frames allocates once.
void to_rgb8(const raster::Image<raster::Rgba8>& image, Rgb8Image& out);
raster::ColorImage to_color_image(const Rgb8Image& image);

// The extensions write_image knows, for messages and --help.
inline constexpr const char* kWrittenFormats = ".png, .jpg, .ppm, .bmp or .tga";

// Format from the extension: .png, .jpg or .jpeg (lossy, quality kJpegQuality), .ppm (P3 unless `ppm` says Binary),
// .bmp (24-bit, uncompressed), .tga (24-bit, run-length encoded).
// Throws InputError naming the path.
void write_image(const std::filesystem::path& path, const Rgb8Image& image, PpmEncoding ppm = PpmEncoding::Ascii,
                 PngCompression png = PngCompression::Fast);
void write_image(const std::filesystem::path& path, const raster::ColorImage& image, PpmEncoding ppm = PpmEncoding::Ascii,
                 PngCompression png = PngCompression::Fast);
// PPM (P3 or P6, any maxval up to 65535), PNG or JPEG, by content. Throws InputError naming the path.
Rgb8Image read_image(const std::filesystem::path& path);

Rgb8Image decode_ppm(std::string_view bytes, const std::string& name);
// A PPM, PNG or JPEG in memory, as read_image decodes a file; `name` prefixes messages.
Rgb8Image decode_image(std::string_view bytes, const std::string& name);
// Throws InputError unless the bytes are a PNG or a JPEG (by signature) within what any reader accepts (65536 on a side,
// 2^28 pixels, as declared) whose PNG chunks all lie inside the file: checked before stb allocates for what it reads.
void check_declared_size(std::string_view bytes, const std::string& name);
std::vector<std::uint8_t> encode_ppm(const Rgb8Image& image, PpmEncoding encoding);
// What encode_ppm puts before the samples: a P6 file is this header and then image.rgb, as they are.
std::string ppm_header(int width, int height, PpmEncoding encoding);
std::vector<std::uint8_t> encode_png(const Rgb8Image& image, PngCompression compression = PngCompression::Fast);
std::vector<std::uint8_t> encode_png16(const Image16& image, PngCompression compression = PngCompression::Fast);
// stb_image_write's baseline JPEG; 90 keeps a flat colour within a few levels while still showing the handout's point
// (question 6) that the format is lossy, blocks and ringing at edges.
inline constexpr int kJpegQuality = 90;
std::vector<std::uint8_t> encode_jpeg(const Rgb8Image& image, int quality = kJpegQuality);
std::vector<std::uint8_t> encode_bmp(const Rgb8Image& image);
std::vector<std::uint8_t> encode_tga(const Rgb8Image& image);

// Writes `bytes` to `path` atomically (temporary file + rename).
void write_file_atomically(const std::filesystem::path& path, const void* bytes, std::size_t size);

bool is_supported_output(const std::filesystem::path& path);

}  // namespace app
