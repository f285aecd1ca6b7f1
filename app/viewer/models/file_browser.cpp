#include "app/viewer/models/file_browser.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace app::viewer {

namespace {

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

}  // namespace

bool is_openable_file(const std::filesystem::path& path) {
    const std::string extension = lower(path.extension().string());
    return extension == ".json" || extension == ".obj" || extension == ".gltf" || extension == ".glb";
}

FolderListing list_folder(const std::filesystem::path& folder) {
    FolderListing listing;
    std::error_code error;
    listing.folder = std::filesystem::absolute(folder, error).lexically_normal();
    if (error) listing.folder = folder;
    if (listing.folder.has_relative_path() && listing.folder.filename().empty()) listing.folder = listing.folder.parent_path();
    std::vector<FileBrowserEntry> folders, files;
    for (std::filesystem::directory_iterator it(listing.folder, std::filesystem::directory_options::skip_permission_denied, error), end;
         !error && it != end; it.increment(error)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code kind_error;
        if (it->is_directory(kind_error)) folders.push_back({name, true});
        else if (it->is_regular_file(kind_error) && is_openable_file(it->path())) files.push_back({name, false});
    }
    if (error) {
        listing.error = listing.folder.string() + ": " + error.message();
        folders.clear();
        files.clear();
    }
    const auto by_name = [](const FileBrowserEntry& a, const FileBrowserEntry& b) {
        const std::string la = lower(a.name), lb = lower(b.name);
        return la != lb ? la < lb : a.name < b.name;
    };
    std::sort(folders.begin(), folders.end(), by_name);
    std::sort(files.begin(), files.end(), by_name);
    if (listing.folder.has_relative_path()) listing.entries.push_back({"..", true});
    listing.entries.insert(listing.entries.end(), folders.begin(), folders.end());
    listing.entries.insert(listing.entries.end(), files.begin(), files.end());
    return listing;
}

}  // namespace app::viewer
