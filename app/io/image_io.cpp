#include "app/io/image_io.h"

#include "app/io/file_extension.h"
#include "app/scene/error.h"

#include <spng.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>

namespace app {
namespace fs = std::filesystem;

namespace {
// The largest image any reader accepts: 65536 on a side and 2^28 pixels (768 MiB as 8-bit RGB).
constexpr long kMaxDecodedSide = 65536;
constexpr long kMaxDecodedPixels = 1L << 28;
}  // namespace

Rgb8Image to_rgb8(const raster::ColorImage& image) {
    Rgb8Image out{image.width(), image.height(), {}};
    out.rgb.reserve(image.size() * 3);
    for (std::size_t i = 0; i < image.size(); ++i) {
        const raster::Color& c = image.data()[i];
        out.rgb.push_back(raster::to_byte(c.r));
        out.rgb.push_back(raster::to_byte(c.g));
        out.rgb.push_back(raster::to_byte(c.b));
    }
    return out;
}

Rgb8Image to_rgb8(const raster::Image<raster::Rgba8>& image) {
    Rgb8Image out;
    to_rgb8(image, out);
    return out;
}

void to_rgb8(const raster::Image<raster::Rgba8>& image, Rgb8Image& out) {
    const std::size_t n = image.size();
    out.width = image.width();
    out.height = image.height();
    out.rgb.resize(n * 3);
    if (n == 0) return;
    const raster::Rgba8* p = image.data();
    std::uint8_t* q = out.rgb.data();
    // A pixel's four bytes stored whole, the next pixel's store overwriting its alpha: one store a pixel, where three
    // byte stores made this copy the longest part of a frame written to stdout. The last pixel's store would pass the
    // end by a byte, so it is written byte by byte.
    static_assert(sizeof(raster::Rgba8) == 4);
    for (std::size_t i = 0; i + 1 < n; ++i) std::memcpy(q + 3 * i, &p[i], 4);
    q[3 * n - 3] = p[n - 1].r;
    q[3 * n - 2] = p[n - 1].g;
    q[3 * n - 1] = p[n - 1].b;
}

raster::ColorImage to_color_image(const Rgb8Image& image) {
    raster::ColorImage out(image.width, image.height);
    for (std::size_t i = 0; i < out.size(); ++i)
        out.data()[i] = {raster::from_byte(image.rgb[3 * i]), raster::from_byte(image.rgb[3 * i + 1]),
                         raster::from_byte(image.rgb[3 * i + 2])};
    return out;
}

bool is_supported_output(const fs::path& path) {
    const std::string ext = lower_extension(path);
    return ext == ".png" || ext == ".ppm" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tga";
}

std::string ppm_header(int width, int height, PpmEncoding encoding) {
    return (encoding == PpmEncoding::Ascii ? "P3\n" : "P6\n") + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
}

std::vector<std::uint8_t> encode_ppm(const Rgb8Image& image, PpmEncoding encoding) {
    const std::string header = ppm_header(image.width, image.height, encoding);
    std::vector<std::uint8_t> out(header.begin(), header.end());
    if (encoding == PpmEncoding::Binary) {
        out.insert(out.end(), image.rgb.begin(), image.rgb.end());
        return out;
    }
    // One pixel per line, as the handout's writer does.
    char buffer[16];
    for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
        const int n = std::snprintf(buffer, sizeof buffer, "%d %d %d\n", image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]);
        out.insert(out.end(), buffer, buffer + n);
    }
    return out;
}

namespace {

// One PNG of 8-bit or 16-bit samples (the latter in host order, which libspng turns to PNG's big-endian order).
std::vector<std::uint8_t> encode_png_samples(int width, int height, int bit_depth, int color_type, const void* samples, std::size_t size,
                                             PngCompression compression) {
    const auto fail = [&](int code) {
        return InputError("cannot encode a " + std::to_string(width) + " x " + std::to_string(height) + " PNG: " + spng_strerror(code));
    };
    const std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(SPNG_CTX_ENCODER), spng_ctx_free);
    if (!ctx) throw fail(SPNG_EMEM);
    const bool fast = compression == PngCompression::Fast;
    spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, fast ? 1 : 9);
    spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, fast ? SPNG_FILTER_CHOICE_NONE : SPNG_FILTER_CHOICE_SUB);
    spng_ihdr header{};
    header.width = static_cast<std::uint32_t>(width);
    header.height = static_cast<std::uint32_t>(height);
    header.bit_depth = static_cast<std::uint8_t>(bit_depth);
    header.color_type = static_cast<std::uint8_t>(color_type);
    if (const int e = spng_set_ihdr(ctx.get(), &header)) throw fail(e);
    if (const int e = spng_encode_image(ctx.get(), samples, size, SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE)) throw fail(e);
    std::size_t png_size = 0;
    int error = 0;
    const std::unique_ptr<void, decltype(&std::free)> png(spng_get_png_buffer(ctx.get(), &png_size, &error), std::free);
    if (!png) throw fail(error);
    const auto* bytes = static_cast<const std::uint8_t*>(png.get());
    return {bytes, bytes + png_size};
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Rgb8Image& image, PngCompression compression) {
    return encode_png_samples(image.width, image.height, 8, SPNG_COLOR_TYPE_TRUECOLOR, image.rgb.data(), image.rgb.size(), compression);
}

std::vector<std::uint8_t> encode_png16(const Image16& image, PngCompression compression) {
    return encode_png_samples(image.width, image.height, 16, image.channels == 1 ? SPNG_COLOR_TYPE_GRAYSCALE : SPNG_COLOR_TYPE_TRUECOLOR,
                              image.samples.data(), image.samples.size() * sizeof(std::uint16_t), compression);
}

namespace {

// stb_image_write's writers call back with the bytes; they land in one vector.
void append_bytes(void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<std::uint8_t>*>(context);
    bytes->insert(bytes->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
}

InputError cannot_encode(const Rgb8Image& image, const char* format) {
    return InputError("cannot encode a " + std::to_string(image.width) + " x " + std::to_string(image.height) + " " + format);
}

}  // namespace

std::vector<std::uint8_t> encode_jpeg(const Rgb8Image& image, int quality) {
    std::vector<std::uint8_t> out;
    if (!stbi_write_jpg_to_func(append_bytes, &out, image.width, image.height, 3, image.rgb.data(), quality))
        throw cannot_encode(image, "JPEG");
    return out;
}

std::vector<std::uint8_t> encode_bmp(const Rgb8Image& image) {
    std::vector<std::uint8_t> out;
    if (!stbi_write_bmp_to_func(append_bytes, &out, image.width, image.height, 3, image.rgb.data())) throw cannot_encode(image, "BMP");
    return out;
}

std::vector<std::uint8_t> encode_tga(const Rgb8Image& image) {
    std::vector<std::uint8_t> out;
    if (!stbi_write_tga_to_func(append_bytes, &out, image.width, image.height, 3, image.rgb.data())) throw cannot_encode(image, "TGA");
    return out;
}

void write_file_atomically(const fs::path& path, const void* bytes, std::size_t size) {
    const fs::path temporary = path.string() + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
        if (!file) throw InputError(path.string() + ": cannot write: " + std::strerror(errno));
        file.write(static_cast<const char*>(bytes), static_cast<std::streamsize>(size));
        file.flush();
        if (!file) {
            std::error_code ignored;
            fs::remove(temporary, ignored);
            throw InputError(path.string() + ": write failed: " + std::strerror(errno));
        }
    }
    std::error_code ec;
    fs::rename(temporary, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw InputError(path.string() + ": cannot write: " + ec.message());
    }
}

void write_image(const fs::path& path, const Rgb8Image& image, PpmEncoding ppm, PngCompression png) {
    const std::string ext = lower_extension(path);
    std::vector<std::uint8_t> bytes;
    if (ext == ".png") bytes = encode_png(image, png);
    else if (ext == ".ppm") bytes = encode_ppm(image, ppm);
    else if (ext == ".jpg" || ext == ".jpeg") bytes = encode_jpeg(image);
    else if (ext == ".bmp") bytes = encode_bmp(image);
    else if (ext == ".tga") bytes = encode_tga(image);
    else throw InputError(path.string() + ": unknown image format '" + ext + "' (use " + kWrittenFormats + ")");
    write_file_atomically(path, bytes.data(), bytes.size());
}

void write_image(const fs::path& path, const raster::ColorImage& image, PpmEncoding ppm, PngCompression png) {
    write_image(path, to_rgb8(image), ppm, png);
}

namespace {

// A reader of the PPM header tokens: whitespace and '#' comments between them.
class PpmTokens {
public:
    PpmTokens(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

    long number(const char* what) {
        skip_space_and_comments();
        const std::size_t start = pos_;
        long value = 0;
        while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
            value = value * 10 + (bytes_[pos_] - '0');
            if (value > 1'000'000'000) fail(std::string(what) + " is too large");
            ++pos_;
        }
        if (pos_ == start) fail(pos_ >= bytes_.size() ? std::string("truncated before the ") + what : std::string("expected ") + what);
        return value;
    }
    // After maxval, a single whitespace byte separates the header from P6 data.
    void end_of_header() {
        if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) fail("no whitespace after the header");
        ++pos_;
    }
    std::size_t position() const { return pos_; }
    [[noreturn]] void fail(const std::string& problem) const { throw InputError(name_ + ": " + problem); }

private:
    void skip_space_and_comments() {
        while (pos_ < bytes_.size()) {
            if (std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
            else if (bytes_[pos_] == '#') while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
            else break;
        }
    }
    std::string_view bytes_;
    std::string name_;
    std::size_t pos_ = 2;  // after the magic
};

}  // namespace

Rgb8Image decode_ppm(std::string_view bytes, const std::string& name) {
    if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '3' && bytes[1] != '6'))
        throw InputError(name + ": not a PPM file (expected P3 or P6)");
    const bool ascii = bytes[1] == '3';
    PpmTokens tokens(bytes, name);
    const long width = tokens.number("width"), height = tokens.number("height"), maxval = tokens.number("maxval");
    if (width <= 0 || height <= 0) tokens.fail("image size " + std::to_string(width) + " x " + std::to_string(height) + " is empty");
    if (width > kMaxDecodedSide || height > kMaxDecodedSide || width * height > kMaxDecodedPixels) tokens.fail("image size is too large");
    if (maxval <= 0 || maxval > 65535) tokens.fail("maxval " + std::to_string(maxval) + " outside 1..65535");
    Rgb8Image image{static_cast<int>(width), static_cast<int>(height), {}};
    const std::size_t samples = static_cast<std::size_t>(width * height * 3);
    image.rgb.resize(samples);
    auto to_byte = [maxval](long v) { return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval); };
    if (ascii) {
        for (std::size_t i = 0; i < samples; ++i) {
            const long v = tokens.number("a sample");
            if (v > maxval) tokens.fail("sample " + std::to_string(v) + " above maxval " + std::to_string(maxval));
            image.rgb[i] = to_byte(v);
        }
        return image;
    }
    tokens.end_of_header();
    const std::size_t sample_bytes = maxval > 255 ? 2 : 1;
    const std::size_t start = tokens.position();
    if (bytes.size() - start < samples * sample_bytes)
        tokens.fail("truncated pixel data (" + std::to_string(bytes.size() - start) + " of " + std::to_string(samples * sample_bytes) + " bytes)");
    for (std::size_t i = 0; i < samples; ++i) {
        const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + start + i * sample_bytes);
        const long v = sample_bytes == 2 ? (p[0] << 8 | p[1]) : p[0];
        if (v > maxval) tokens.fail("sample " + std::to_string(v) + " above maxval " + std::to_string(maxval));
        image.rgb[i] = to_byte(v);
    }
    return image;
}

Rgb8Image read_image(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path.string() + ": cannot open: " + std::strerror(errno));
    std::ostringstream content;
    content << file.rdbuf();
    return decode_image(content.str(), path.string());
}

namespace {

// stb reserves each PNG data chunk's declared length before it reads the chunk, so a 1 KB file that declares a 1.7 GB
// chunk has it ask for 1.7 GB (a find of tests/fuzz). Every chunk must lie inside the file. And stb copies an empty
// IDAT chunk that comes before any image data into the buffer it has not allocated yet: memcpy to NULL, undefined
// (another find of tests/fuzz). No encoder writes one, so it is refused.
constexpr std::string_view kPngSignature("\x89PNG\r\n\x1a\n", 8);
constexpr std::string_view kJpegSignature("\xff\xd8\xff", 3);

void check_png_chunks(std::string_view bytes, const std::string& name) {
    if (bytes.substr(0, kPngSignature.size()) != kPngSignature) return;
    std::size_t at = kPngSignature.size();
    bool image_data = false;
    // Every chunk stb may read, down to one cut off after its length and type (stb reads those 8 bytes and then the
    // data, as a fuzzed 44-byte file with an empty IDAT at its end showed).
    while (at + 8 <= bytes.size()) {  // length, type, data, CRC
        const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + at);
        const std::size_t length = std::size_t{p[0]} << 24 | std::size_t{p[1]} << 16 | std::size_t{p[2]} << 8 | std::size_t{p[3]};
        if (length + 12 > bytes.size() - at)
            throw InputError(name + ": PNG chunk at byte " + std::to_string(at) + " declares " + std::to_string(length) +
                             " bytes, more than the file holds");
        const std::string_view type = bytes.substr(at + 4, 4);
        if (type == "IEND") return;
        if (type == "IDAT" && length == 0 && !image_data)
            throw InputError(name + ": PNG data chunk at byte " + std::to_string(at) + " is empty and comes before any image data");
        image_data = image_data || (type == "IDAT" && length > 0);
        at += 12 + length;
    }
}

// stb_image 2.27 builds a JPEG Huffman table without checking that its 16 code counts sum to at most 256, the size of
// the table, and writes past it; and a scan may select a table that no DHT segment defined, which stb then reads
// uninitialised (an assertion of stb's, or not, by what the memory held). Both are finds of tests/fuzz. The markers
// are walked as stb walks them (segments by their length, entropy-coded data up to the next marker): a table over
// 256 codes, or a scan that needs a table not yet defined, is refused.
void check_jpeg_huffman_tables(std::string_view bytes, const std::string& name) {
    if (bytes.substr(0, kJpegSignature.size()) != kJpegSignature) return;
    const auto byte = [&](std::size_t i) -> std::size_t { return i < bytes.size() ? static_cast<unsigned char>(bytes[i]) : 0; };
    std::size_t at = 2;  // after SOI
    bool defined[2][4] = {};  // [DC, AC][table id]
    bool progressive = false;  // SOF2; stb decodes any other frame's scans over all 64 coefficients
    while (at + 4 <= bytes.size()) {
        const std::size_t marker = byte(at + 1);
        // Not a marker: entropy-coded data, a stuffed 0xff 0x00, fill bytes, or a marker without a length (RSTn, TEM).
        if (byte(at) != 0xff || marker == 0xff || marker == 0x00 || marker == 0x01 || (marker >= 0xd0 && marker <= 0xd8)) {
            ++at;
            continue;
        }
        if (marker == 0xd9) return;  // EOI
        const std::size_t length = byte(at + 2) << 8 | byte(at + 3);  // counts its own two bytes
        if (marker == 0xc4) {
            long left = static_cast<long>(length) - 2;
            for (std::size_t table = at + 4; left > 0;) {  // class and id, 16 counts, then the codes
                std::size_t codes = 0;
                for (std::size_t i = 1; i <= 16; ++i) codes += byte(table + i);
                if (codes > 256)
                    throw InputError(name + ": JPEG Huffman table at byte " + std::to_string(table) + " declares " + std::to_string(codes) +
                                     " codes, more than 256");
                defined[(byte(table) >> 4) & 1][byte(table) & 3] = true;
                left -= static_cast<long>(17 + codes);
                table += 17 + codes;
            }
        }
        if (marker >= 0xc0 && marker <= 0xc3) progressive = marker == 0xc2;
        if (marker == 0xda) {  // SOS: components, each with its DC and AC table, then Ss, Se, Ah Al
            const std::size_t components = byte(at + 4), bands = at + 5 + 2 * components;
            // A sequential scan needs both tables; a progressive one its DC tables for a first DC scan, and its AC
            // tables when it reaches past coefficient 0.
            const bool dc = !progressive || (byte(bands) == 0 && (byte(bands + 2) >> 4) == 0), ac = !progressive || byte(bands + 1) > 0;
            for (std::size_t c = 0; c < components; ++c) {
                const std::size_t tables = byte(at + 6 + 2 * c);
                if ((dc && !defined[0][(tables >> 4) & 3]) || (ac && !defined[1][tables & 3]))
                    throw InputError(name + ": JPEG scan at byte " + std::to_string(at) + " uses a Huffman table that no DHT segment defines");
            }
        }
        at += 2 + length;
    }
}

}  // namespace

void check_declared_size(std::string_view bytes, const std::string& name) {
    // PNG and JPEG only, by their signatures: stb also guesses at TGA, BMP, PSD, GIF, HDR, PIC and PNM, where a 28-byte
    // file can declare 16384 x 16384 pixels of run-length data (a find of tests/fuzz: 19 s and 2 GB to decode under
    // ASan), and its PNM header reader overflows an int.
    if (bytes.substr(0, kPngSignature.size()) != kPngSignature && bytes.substr(0, kJpegSignature.size()) != kJpegSignature)
        throw InputError(name + ": not a PPM, PNG or JPEG image");
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw InputError(name + ": image file too large");
    check_png_chunks(bytes, name);
    check_jpeg_huffman_tables(bytes, name);
    // stb itself only refuses what overflows an int.
    int width = 0, height = 0, channels = 0;
    if (stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &width, &height, &channels) &&
        (width > kMaxDecodedSide || height > kMaxDecodedSide || static_cast<long>(width) * height > kMaxDecodedPixels))
        throw InputError(name + ": image size " + std::to_string(width) + " x " + std::to_string(height) + " is too large");
}

Rgb8Image decode_image(std::string_view bytes, const std::string& name) {
    if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '3' || bytes[1] == '6')) return decode_ppm(bytes, name);
    check_declared_size(bytes, name);
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &width,
                                            &height, &channels, 3);
    if (!pixels) throw InputError(name + ": cannot decode image: " + stbi_failure_reason());
    Rgb8Image image{width, height, std::vector<std::uint8_t>(pixels, pixels + static_cast<std::size_t>(width) * height * 3)};
    stbi_image_free(pixels);
    return image;
}

}  // namespace app
