// A file's extension in lower case, dot included ("photo.PNG" -> ".png"): what picks its reader or writer.
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace app {

inline std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace app
