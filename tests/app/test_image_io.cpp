// Image files (app/io/image_io.h): PPM P3/P6 and PNG round trips, JPEG's bounded loss, the PPM reader's errors, and
// writes that either produce the whole file or leave nothing behind.
#include "app/io/image_io.h"
#include "app/scene/error.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <utility>
#include <unistd.h>

namespace {
namespace fs = std::filesystem;

app::Rgb8Image random_image(int width, int height, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> byte(0, 255);
    app::Rgb8Image image{width, height, {}};
    for (int i = 0; i < width * height * 3; ++i) image.rgb.push_back(static_cast<std::uint8_t>(byte(random)));
    return image;
}

bool same_image(const app::Rgb8Image& a, const app::Rgb8Image& b) { return a.width == b.width && a.height == b.height && a.rgb == b.rgb; }

std::string as_text(const std::vector<std::uint8_t>& bytes) { return {bytes.begin(), bytes.end()}; }

std::string error_of(std::string_view bytes) {
    try {
        app::decode_ppm(bytes, "in.ppm");
    } catch (const app::InputError& e) {
        return e.what();
    }
    return "no error";
}

// A fresh folder per test, removed afterwards.
class ImageFiles : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() /
                  ("rendu_image_io_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(folder_);
        fs::create_directories(folder_);
    }
    void TearDown() override {
        std::error_code ignored;
        fs::permissions(folder_ / "read_only", fs::perms::owner_all, ignored);
        fs::remove_all(folder_, ignored);
    }
    std::vector<fs::path> files_in(const fs::path& folder) const {
        std::vector<fs::path> files;
        for (const auto& entry : fs::recursive_directory_iterator(folder)) files.push_back(entry.path());
        return files;
    }
    fs::path folder_;
};

TEST(Ppm, AsciiAndBinaryRoundTrips) {
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {40, 25}, {7, 3}, {3, 7}}) {
        const app::Rgb8Image image = random_image(w, h, static_cast<unsigned>(w * 100 + h));
        for (const app::PpmEncoding encoding : {app::PpmEncoding::Ascii, app::PpmEncoding::Binary}) {
            const std::string bytes = as_text(app::encode_ppm(image, encoding));
            EXPECT_EQ(bytes.substr(0, 2), encoding == app::PpmEncoding::Ascii ? "P3" : "P6");
            EXPECT_TRUE(same_image(app::decode_ppm(bytes, "round.ppm"), image)) << w << "x" << h;
        }
    }
}

// BMP and TGA go out through stb_image_write; stb_image, an independent reader of both, must find the same bytes.
TEST(BmpAndTga, RoundTripThroughStbImage) {
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {7, 3}, {3, 7}, {40, 25}}) {
        const app::Rgb8Image image = random_image(w, h, static_cast<unsigned>(w * 31 + h));
        for (const bool bmp : {true, false}) {
            const std::vector<std::uint8_t> bytes = bmp ? app::encode_bmp(image) : app::encode_tga(image);
            if (bmp) {
                EXPECT_EQ(as_text(bytes).substr(0, 2), "BM");
            }
            int width = 0, height = 0, channels = 0;
            stbi_uc* pixels = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width, &height, &channels, 3);
            ASSERT_NE(pixels, nullptr) << (bmp ? "BMP " : "TGA ") << w << "x" << h;
            const app::Rgb8Image decoded{width, height, {pixels, pixels + 3 * width * height}};
            stbi_image_free(pixels);
            EXPECT_TRUE(same_image(decoded, image)) << (bmp ? "BMP " : "TGA ") << w << "x" << h;
        }
    }
}

TEST(Rgb8, DropsAlphaPixelByPixelAndReusesTheBuffer) {
    // Each size from none to a few rows, so that the last pixel (written apart from the others) is checked at every
    // position; one buffer goes through all of them, growing and shrinking.
    std::mt19937 random(7);
    std::uniform_int_distribution<int> byte(0, 255);
    app::Rgb8Image out;
    for (const auto& [w, h] : {std::pair{0, 0}, {1, 1}, {2, 1}, {3, 2}, {17, 5}, {1, 9}, {4, 4}}) {
        raster::Image<raster::Rgba8> image(w, h);
        std::vector<std::uint8_t> expected;
        for (std::size_t i = 0; i < image.size(); ++i) {
            const raster::Rgba8 c{static_cast<std::uint8_t>(byte(random)), static_cast<std::uint8_t>(byte(random)),
                                  static_cast<std::uint8_t>(byte(random)), static_cast<std::uint8_t>(byte(random))};
            image.data()[i] = c;
            expected.insert(expected.end(), {c.r, c.g, c.b});
        }
        app::to_rgb8(image, out);
        EXPECT_EQ(out.width, w);
        EXPECT_EQ(out.height, h);
        EXPECT_EQ(out.rgb, expected) << w << "x" << h;
        EXPECT_EQ(app::to_rgb8(image).rgb, expected) << w << "x" << h;
    }
}

TEST(Ppm, BinaryIsItsHeaderThenTheSamples) {
    const app::Rgb8Image image = random_image(5, 3, 2);
    std::vector<std::uint8_t> expected;
    const std::string header = app::ppm_header(5, 3, app::PpmEncoding::Binary);
    EXPECT_EQ(header, "P6\n5 3\n255\n");
    expected.insert(expected.end(), header.begin(), header.end());
    expected.insert(expected.end(), image.rgb.begin(), image.rgb.end());
    EXPECT_EQ(app::encode_ppm(image, app::PpmEncoding::Binary), expected);
}

TEST(Ppm, AsciiLayoutIsTheHandoutsOnePixelPerLine) {
    const app::Rgb8Image image{2, 1, {255, 0, 10, 1, 2, 3}};
    EXPECT_EQ(as_text(app::encode_ppm(image, app::PpmEncoding::Ascii)), "P3\n2 1\n255\n255 0 10\n1 2 3\n");
}

TEST(Ppm, ReaderAcceptsCommentsAndOtherMaxvals) {
    const app::Rgb8Image p3 = app::decode_ppm("P3\n# made by hand\n2 1 # size\n15\n15 0 7\n1 2 3\n", "comments.ppm");
    ASSERT_EQ(p3.width, 2);
    ASSERT_EQ(p3.height, 1);
    // Rescaled to 0..255 with rounding: 7 of 15 is 119, 1 of 15 is 17.
    EXPECT_EQ(p3.rgb, (std::vector<std::uint8_t>{255, 0, 119, 17, 34, 51}));
    const std::string p6_16bit = std::string("P6 1 1 65535\n") + std::string("\xff\xff\x00\x00\x80\x00", 6);
    EXPECT_EQ(app::decode_ppm(p6_16bit, "wide.ppm").rgb, (std::vector<std::uint8_t>{255, 0, 128}));
}

TEST(Ppm, ReaderErrorsNameTheFile) {
    const std::string good_p6 = as_text(app::encode_ppm(random_image(4, 3, 1), app::PpmEncoding::Binary));
    const std::string good_p3 = as_text(app::encode_ppm(random_image(4, 3, 1), app::PpmEncoding::Ascii));
    const std::vector<std::pair<const char*, std::string>> bad{
        {"truncated P6 data", good_p6.substr(0, good_p6.size() - 1)},
        {"truncated P3 data", good_p3.substr(0, good_p3.size() - 6)},
        {"truncated header", "P6\n4 3\n"},
        {"empty", ""},
        {"bad magic P5", "P5\n1 1\n255\n\x01"},
        {"bad magic", "Q3\n1 1\n255\n1 2 3\n"},
        {"maxval 0", "P3\n1 1\n0\n0 0 0\n"},
        {"maxval too large", "P3\n1 1\n70000\n0 0 0\n"},
        {"sample above maxval", "P3\n1 1\n15\n16 0 0\n"},
        {"zero width", "P3\n0 1\n255\n"},
        {"not a number", "P3\nfour 1\n255\n"},
    };
    for (const auto& [what, bytes] : bad) {
        const std::string message = error_of(bytes);
        EXPECT_EQ(message.rfind("in.ppm: ", 0), 0u) << what << ": " << message;
    }
    EXPECT_NE(error_of("P3\n1 1\n0\n0 0 0\n").find("maxval"), std::string::npos);
    EXPECT_NE(error_of(good_p6.substr(0, good_p6.size() - 1)).find("truncated"), std::string::npos);
}

TEST_F(ImageFiles, PngRoundTrip) {
    const app::Rgb8Image image = random_image(40, 25, 2);
    const std::vector<std::uint8_t> png = app::encode_png(image);
    ASSERT_GE(png.size(), 8u);
    EXPECT_EQ(as_text(png).substr(0, 8), "\x89PNG\r\n\x1a\n");
    const fs::path path = folder_ / "round.png";
    app::write_image(path, image);
    EXPECT_TRUE(same_image(app::read_image(path), image));
}

// Both compressions are lossless and readable by another decoder (stb's); on a picture with flat areas and smooth
// gradients, as renders are, 'small' is smaller.
TEST_F(ImageFiles, PngCompressionsAreLosslessAndSmallIsSmaller) {
    app::Rgb8Image image{256, 128, {}};
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const bool disc = (x - 128) * (x - 128) + (y - 64) * (y - 64) < 40 * 40;
            image.rgb.push_back(static_cast<std::uint8_t>(disc ? 200 : x));
            image.rgb.push_back(static_cast<std::uint8_t>(disc ? 40 : y * 2));
            image.rgb.push_back(static_cast<std::uint8_t>(disc ? 90 : 30));
        }
    const std::vector<std::uint8_t> fast = app::encode_png(image, app::PngCompression::Fast);
    const std::vector<std::uint8_t> small = app::encode_png(image, app::PngCompression::Small);
    EXPECT_LT(small.size(), fast.size());
    for (const auto& [name, compression] : {std::pair{"fast.png", app::PngCompression::Fast}, std::pair{"small.png", app::PngCompression::Small}}) {
        const fs::path path = folder_ / name;
        app::write_image(path, image, app::PpmEncoding::Ascii, compression);
        EXPECT_TRUE(same_image(app::read_image(path), image)) << name;
    }
}

// The handout's question 6: JPEG is lossy. A smooth picture comes back close to what was written, a noisy one does
// not come back exactly.
TEST_F(ImageFiles, JpegIsCloseOnSmoothImagesAndLossyOnNoise) {
    app::Rgb8Image smooth{48, 32, {}};
    for (int y = 0; y < smooth.height; ++y)
        for (int x = 0; x < smooth.width; ++x)
            for (int v : {4 * x + 20, 6 * y + 30, 128}) smooth.rgb.push_back(static_cast<std::uint8_t>(v));
    const std::vector<std::uint8_t> jpeg = app::encode_jpeg(smooth);
    ASSERT_GE(jpeg.size(), 3u);
    EXPECT_EQ(as_text(jpeg).substr(0, 3), "\xff\xd8\xff") << "JPEG SOI marker";
    const fs::path path = folder_ / "smooth.jpg";
    app::write_image(path, smooth);
    const app::Rgb8Image back = app::read_image(path);
    ASSERT_EQ(back.width, smooth.width);
    ASSERT_EQ(back.height, smooth.height);
    int worst = 0;
    long total = 0;
    for (std::size_t i = 0; i < smooth.rgb.size(); ++i) {
        const int d = std::abs(int(back.rgb[i]) - int(smooth.rgb[i]));
        worst = std::max(worst, d);
        total += d;
    }
    EXPECT_LE(worst, 12);
    EXPECT_LT(static_cast<double>(total) / static_cast<double>(smooth.rgb.size()), 2.0);

    const app::Rgb8Image noise = random_image(16, 16, 7);
    app::write_image(folder_ / "noise.JPEG", noise);
    const app::Rgb8Image noisy_back = app::read_image(folder_ / "noise.JPEG");
    ASSERT_EQ(noisy_back.rgb.size(), noise.rgb.size());
    EXPECT_NE(noisy_back.rgb, noise.rgb);
}

TEST_F(ImageFiles, PpmFilesRoundTripThroughTheDisk) {
    const app::Rgb8Image image = random_image(9, 5, 3);
    app::write_image(folder_ / "ascii.ppm", image, app::PpmEncoding::Ascii);
    app::write_image(folder_ / "binary.PPM", image, app::PpmEncoding::Binary);
    EXPECT_TRUE(same_image(app::read_image(folder_ / "ascii.ppm"), image));
    EXPECT_TRUE(same_image(app::read_image(folder_ / "binary.PPM"), image));
}

TEST_F(ImageFiles, ColourImagesAreQuantisedByRounding) {
    raster::ColorImage image(3, 1);
    image(0, 0) = {0.05f, 0.5f, 1.5f};  // 12.75 -> 13, 127.5 -> 128, clamped -> 255
    image(1, 0) = {-1.0f, 0.998f, 0.002f};
    image(2, 0) = {1.0f, 0.0f, 0.2f};
    app::write_image(folder_ / "q.png", image);
    EXPECT_EQ(app::read_image(folder_ / "q.png").rgb, (std::vector<std::uint8_t>{13, 128, 255, 0, 254, 1, 255, 0, 51}));
}

TEST_F(ImageFiles, WriteToAnUnwritableFolderThrowsAndLeavesNoFile) {
    const app::Rgb8Image image = random_image(4, 4, 4);
    // A folder that does not exist, and a "folder" that is a file: the second is unwritable even for root.
    std::ofstream(folder_ / "plain_file") << "x";
    const std::vector<fs::path> targets{folder_ / "no_such_folder" / "out.png", folder_ / "plain_file" / "out.png",
                                        folder_ / "no_such_folder" / "out.ppm"};
    for (const fs::path& target : targets) {
        EXPECT_THROW(app::write_image(target, image), app::InputError) << target;
        try {
            app::write_image(target, image);
        } catch (const app::InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(target.string() + ": ", 0), 0u) << e.what();
        }
    }
    EXPECT_EQ(files_in(folder_), std::vector<fs::path>{folder_ / "plain_file"});

    if (::geteuid() != 0) {  // permissions do not stop root
        const fs::path read_only = folder_ / "read_only";
        fs::create_directories(read_only);
        fs::permissions(read_only, fs::perms::owner_read | fs::perms::owner_exec);
        EXPECT_THROW(app::write_image(read_only / "out.png", image), app::InputError);
        fs::permissions(read_only, fs::perms::owner_all);
        EXPECT_TRUE(fs::is_empty(read_only));
    }
}

TEST_F(ImageFiles, UnknownExtensionIsRefusedBeforeWriting) {
    EXPECT_THROW(app::write_image(folder_ / "out.gif", random_image(2, 2, 5)), app::InputError);
    EXPECT_TRUE(fs::is_empty(folder_));
    EXPECT_TRUE(app::is_supported_output("a.PNG"));
    EXPECT_TRUE(app::is_supported_output("dir/a.ppm"));
    EXPECT_TRUE(app::is_supported_output("a.jpg"));
    EXPECT_TRUE(app::is_supported_output("a.JPEG"));
    EXPECT_TRUE(app::is_supported_output("a.bmp"));
    EXPECT_TRUE(app::is_supported_output("a.TGA"));
    EXPECT_FALSE(app::is_supported_output("a.gif"));
    EXPECT_FALSE(app::is_supported_output("frames"));
}

TEST_F(ImageFiles, RewritingReplacesTheWholeFile) {
    const fs::path path = folder_ / "again.ppm";
    app::write_image(path, random_image(30, 30, 6), app::PpmEncoding::Ascii);
    const app::Rgb8Image small = random_image(2, 2, 7);
    app::write_image(path, small, app::PpmEncoding::Ascii);
    EXPECT_TRUE(same_image(app::read_image(path), small));
    EXPECT_EQ(files_in(folder_), std::vector<fs::path>{path});  // no temporary left
}

TEST_F(ImageFiles, ReadingAMissingOrCorruptFileNamesIt) {
    const fs::path missing = folder_ / "missing.png", corrupt = folder_ / "corrupt.png";
    std::ofstream(corrupt) << "not a png";
    for (const fs::path& path : {missing, corrupt}) {
        try {
            app::read_image(path);
            ADD_FAILURE() << path << ": no error";
        } catch (const app::InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": ", 0), 0u) << e.what();
        }
    }
}

// What stb would allocate for before it finds the data missing is refused first (tests/fuzz found both): a PNG chunk
// declaring more bytes than the file holds, and formats other than PNG and JPEG, where a few bytes of run-length data
// can declare 16384 x 16384 pixels.
// decode_image's refusal of `bytes`, or "" when it decodes them.
std::string refusal(const std::string& bytes, const std::string& name) {
    try {
        app::decode_image(bytes, name);
    } catch (const app::InputError& e) {
        return e.what();
    }
    return "";
}

std::string fuzz_regression(const std::string& name) {
    std::ifstream file(RENDU_DOCS_DIR "/../tests/fuzz/regressions/image/" + name, std::ios::binary);
    return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

TEST(DecodeImage, RefusesLyingPngChunksBadJpegHuffmanTablesAndOtherFormats) {
    const app::Rgb8Image image{3, 2, std::vector<std::uint8_t>(18, 200)};
    const std::vector<std::uint8_t> png = app::encode_png(image);
    const std::string valid(png.begin(), png.end());
    EXPECT_EQ(app::decode_image(valid, "ok.png").rgb, image.rgb);
    // The first chunk after the signature is IHDR (13 bytes); make it declare 2^30.
    std::string lying = valid;
    lying[8] = '\x40';
    EXPECT_NE(refusal(lying, "lying.png").find("lying.png: PNG chunk at byte 8 declares 1073741837 bytes"), std::string::npos);
    // An empty IDAT chunk between IHDR (8 + 25 bytes) and the real data.
    std::string empty_idat = valid;
    empty_idat.insert(33, std::string("\0\0\0\0IDAT\x35\xaf\x06\x1e", 12));
    EXPECT_EQ(refusal(empty_idat, "empty.png"), "empty.png: PNG data chunk at byte 33 is empty and comes before any image data");
    // The same chunk at the very end, without room for its CRC: stb reads it all the same.
    EXPECT_EQ(refusal(fuzz_regression("png_empty_idat_cut_off_at_the_end"), "cut.png"),
              "cut.png: PNG chunk at byte 33 declares 0 bytes, more than the file holds");
    // A JPEG whose Huffman table declares 4080 codes (tests/fuzz found stb writing past its 257-entry table).
    EXPECT_EQ(refusal(fuzz_regression("jpeg_huffman_table_over_256_codes"), "huffman.jpg"),
              "huffman.jpg: JPEG Huffman table at byte 8 declares 4080 codes, more than 256");
    // A progressive JPEG whose second scan selects an AC table that no DHT segment has defined yet.
    EXPECT_EQ(refusal(fuzz_regression("jpeg_scan_uses_an_undefined_huffman_table"), "scan.jpg"),
              "scan.jpg: JPEG scan at byte 316 uses a Huffman table that no DHT segment defines");
    const std::string tga("\x00\x00\x0a\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x40\x00\x40\x18\x00\xff", 19);
    EXPECT_EQ(refusal(tga, "run.tga"), "run.tga: not a PPM, PNG or JPEG image");
}

}  // namespace
