// The files of the --aov buffers beside a frame (docs/aov.md): frame.png gives frame.depth.exr, frame.mesh_id.exr, ...
// and with --aov-png frame.depth.png, ... Each is written whole or not at all.
#pragma once

#include "app/io/image_io.h"
#include "app/render/aov.h"

#include <filesystem>
#include <vector>

namespace app {

// Beside `frame`, named after it: its folder, its stem, the buffer's name, then `extension` (".exr" or ".png").
std::filesystem::path aov_path(const std::filesystem::path& frame, Aov aov, const char* extension);

// A 16-bit picture of one buffer: depth (near black, far and background white) and position (each axis) stretched
// over the covered range, normal as 0.5 + 0.5 n, uv clamped to 0..1, each id in a colour of its own, background black.
Image16 aov_preview(const AovBuffers& buffers, Aov aov);

// Writes every buffer of `buffers.set` (and its preview, with `previews`); returns the paths, in kAovNames' order.
// When one cannot be written, those already written are removed before the InputError goes on.
std::vector<std::filesystem::path> write_aov_files(const std::filesystem::path& frame, const AovBuffers& buffers, bool previews,
                                                   PngCompression png = PngCompression::Fast);

}  // namespace app
