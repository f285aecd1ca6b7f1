// What --out names for --frames: the frames on stdout, one image file, a folder of frame_NNNN.png, or a frame
// pattern (orbit/f_%04d.png, as ffmpeg's image2 muxer reads and writes them). Decided once, from the name and how
// many frames are rendered, so that a name that cannot mean what was asked is refused before anything is written.
#pragma once

#include <filesystem>
#include <string>

namespace app {

class FrameOutput {
public:
    enum class Kind { Stdout, File, Folder, Pattern };

    // Throws UsageError (exit 2) with one line saying what to write instead:
    // - "-": every frame to stdout;
    // - a name holding one printf integer conversion (%d, %4d, %04d; %% is a percent sign) and ending in an image
    //   extension: a pattern, filled with each frame's index in the orbit;
    // - an existing folder, or a name ending in '/': a folder;
    // - a name ending in .png, .jpg, .jpeg, .ppm, .bmp or .tga: that file, when one frame is rendered (more is an
    //   error);
    // - a name ending in another image or video format (.exr, .gif, .tif, .mp4, ...) is an error;
    // - any other name is a folder (run.1, bunny.obj_frames).
    // Without a conversion, each %% is a percent sign of the file's or folder's name.
    static FrameOutput of(const std::string& out, int frames_rendered);

    Kind kind() const { return kind_; }
    // Where orbit frame `index` goes (not for Stdout).
    std::filesystem::path path_of(int index) const;
    // The folder frame `index` is written into, to be created first; empty when none is needed.
    std::filesystem::path folder_of(int index) const;

private:
    FrameOutput(Kind kind, std::string name) : kind_(kind), name_(std::move(name)) {}
    Kind kind_;
    std::string name_;
    // A pattern's conversion: name_[conversion_begin_, conversion_end_) is replaced by the index, at least width_
    // digits, padded with zeros or spaces.
    std::size_t conversion_begin_ = 0, conversion_end_ = 0;
    int width_ = 0;
    bool zero_pad_ = false;
};

}  // namespace app
