#include "app/io/exr_io.h"

#include "app/io/image_io.h"
#include "app/scene/error.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>

#include <exception>
#include <string>

namespace app {
namespace fs = std::filesystem;

namespace {

Imf::PixelType pixel_type(ExrChannel::Type t) { return t == ExrChannel::Type::Uint ? Imf::UINT : Imf::FLOAT; }

}  // namespace

std::vector<std::uint8_t> encode_exr(int width, int height, std::span<const ExrChannel> channels) {
    Imf::Header header(width, height);
    // zlib's level 1: measured on ten 1920x1080 frames of the built-in scene with every buffer, 4.05 s and 107 MB
    // against level 4's (the default) 5.24 s and 100 MB; uncompressed, 874 MB took 5.03 s to reach the disk.
    header.compression() = Imf::ZIP_COMPRESSION;
    header.zipCompressionLevel() = 1;
    Imf::FrameBuffer frame;
    for (const ExrChannel& c : channels) {
        header.channels().insert(c.name, Imf::Channel(pixel_type(c.type)));
        // Slices take a non-const base, but an output file only reads through it.
        char* base = static_cast<char*>(const_cast<void*>(c.base));
        frame.insert(c.name, Imf::Slice(pixel_type(c.type), base, c.stride, c.stride * static_cast<std::size_t>(width)));
    }
    Imf::StdOSStream stream;
    {
        Imf::OutputFile file(stream, header);  // the file's closing writes its offset table: close it before reading
        file.setFrameBuffer(frame);
        file.writePixels(height);
    }
    const std::string bytes = stream.str();
    return {bytes.begin(), bytes.end()};
}

void write_exr(const fs::path& path, int width, int height, std::span<const ExrChannel> channels) {
    std::vector<std::uint8_t> bytes;
    try {
        bytes = encode_exr(width, height, channels);
    } catch (const std::exception& e) {
        throw InputError(path.string() + ": cannot encode OpenEXR: " + e.what());
    }
    write_file_atomically(path, bytes.data(), bytes.size());
}

ExrImage read_exr(const fs::path& path) {
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i window = file.header().dataWindow();
        ExrImage image;
        image.width = window.max.x - window.min.x + 1;
        image.height = window.max.y - window.min.y + 1;
        const std::size_t count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
        Imf::FrameBuffer frame;
        // Slices are addressed from the data window's origin: base is where pixel (0, 0) would be.
        const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(window.min.x) + static_cast<std::ptrdiff_t>(window.min.y) * image.width;
        for (auto c = file.header().channels().begin(); c != file.header().channels().end(); ++c) {
            const std::size_t row = 4 * static_cast<std::size_t>(image.width);
            if (c.channel().type == Imf::UINT) {
                std::vector<std::uint32_t>& v = image.uints[c.name()];
                v.resize(count);
                frame.insert(c.name(), Imf::Slice(Imf::UINT, reinterpret_cast<char*>(v.data() - origin), 4, row));
            } else if (c.channel().type == Imf::FLOAT) {
                std::vector<float>& v = image.floats[c.name()];
                v.resize(count);
                frame.insert(c.name(), Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(v.data() - origin), 4, row));
            } else {
                throw InputError(path.string() + ": channel " + c.name() + " holds 16-bit floats; rendu reads 32-bit channels only");
            }
        }
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        return image;
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(path.string() + ": not a readable OpenEXR file: " + e.what());
    }
}

}  // namespace app
