#include "app/cli/frame_output.h"

#include "app/io/file_extension.h"
#include "app/io/image_io.h"
#include "app/scene/error.h"

#include <cctype>
#include <cstdio>
#include <system_error>

namespace app {

namespace fs = std::filesystem;

namespace {

// Image and video formats rendu does not write: such a name is surely meant as a file, not a folder. Any other
// extension is part of a folder's name (run.1/, bunny.obj_frames/).
bool is_unwritten_format(const std::string& ext) {
    static const char* const kUnwritten[] = {".gif", ".tif", ".tiff", ".webp", ".exr", ".hdr", ".pgm",
                                             ".pnm", ".pbm", ".avif", ".heic", ".mp4", ".mkv", ".mov", ".avi", ".webm"};
    for (const char* known : kUnwritten)
        if (ext == known) return true;
    return false;
}

// The name with each %% made one %, as the file will be named.
std::string unescaped(const std::string& s, std::size_t begin, std::size_t end) {
    std::string r;
    for (std::size_t i = begin; i < end; ++i) {
        r += s[i];
        if (s[i] == '%') ++i;  // a %% pair; a lone % never reaches here
    }
    return r;
}

}  // namespace

FrameOutput FrameOutput::of(const std::string& out, int frames_rendered) {
    if (out.empty()) throw UsageError("--out is empty: name a file, a folder, a frame pattern or -");
    if (out == "-") return {Kind::Stdout, out};
    const std::string where = "--out " + out + ": ";

    // A printf pattern: one integer conversion, %% for a percent sign.
    std::size_t conversions = 0, begin = 0, end = 0;
    int width = 0;
    bool zero_pad = false;
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (out[i] != '%') continue;
        if (i + 1 < out.size() && out[i + 1] == '%') {
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        const bool zero = j < out.size() && out[j] == '0';
        if (zero) ++j;
        int w = 0, digits = 0;
        while (j < out.size() && std::isdigit(static_cast<unsigned char>(out[j])) && digits < 2) w = 10 * w + (out[j++] - '0'), ++digits;
        if (j >= out.size() || out[j] != 'd')
            throw UsageError(where + "a frame pattern takes %d, %Nd or %0Nd (N up to 99), such as frames/f_%04d.png; write %% for a percent sign");
        ++conversions;
        begin = i, end = j + 1, width = w, zero_pad = zero;
        i = j;
    }
    if (conversions > 1) throw UsageError(where + "a frame pattern holds one %d, for the frame's index");
    if (conversions == 1) {
        if (!is_supported_output(unescaped(out, 0, begin) + "0" + unescaped(out, end, out.size())))
            throw UsageError(where + "a frame pattern must end in " + kWrittenFormats + ", such as frames/f_%04d.png");
        FrameOutput f(Kind::Pattern, out);
        f.conversion_begin_ = begin, f.conversion_end_ = end, f.width_ = width, f.zero_pad_ = zero_pad;
        return f;
    }
    // No conversion: the %% pairs are percent signs, and the name is a file or a folder like any other (100%%.png is
    // the file 100%.png).
    const std::string name = unescaped(out, 0, out.size());
    std::error_code ec;
    if (name.back() == '/' || fs::is_directory(name, ec)) return {Kind::Folder, name};
    const std::string ext = lower_extension(name);
    if (is_unwritten_format(ext))
        throw UsageError(where + ext + " is not an image format rendu writes: name a " + kWrittenFormats +
                         " file, a folder, or a frame pattern such as frames/f_%04d.png");
    if (!is_supported_output(name)) return {Kind::Folder, name};
    if (frames_rendered != 1)
        throw UsageError(where + "one file for " + std::to_string(frames_rendered) +
                         " frames: name a folder (frames/) or a frame pattern such as frames/f_%04d" + ext);
    return {Kind::File, name};
}

fs::path FrameOutput::path_of(int index) const {
    switch (kind_) {
        case Kind::File: return name_;
        case Kind::Folder: {
            char name[32];
            std::snprintf(name, sizeof name, "frame_%04d.png", index);
            return fs::path(name_) / name;
        }
        case Kind::Pattern: {
            std::string digits = std::to_string(index);
            if (static_cast<int>(digits.size()) < width_) digits.insert(0, static_cast<std::size_t>(width_) - digits.size(), zero_pad_ ? '0' : ' ');
            return unescaped(name_, 0, conversion_begin_) + digits + unescaped(name_, conversion_end_, name_.size());
        }
        case Kind::Stdout: break;
    }
    return {};
}

fs::path FrameOutput::folder_of(int index) const {
    switch (kind_) {
        case Kind::Folder: return name_;
        case Kind::Pattern: return path_of(index).parent_path();
        case Kind::File:
        case Kind::Stdout: break;
    }
    return {};
}

}  // namespace app
