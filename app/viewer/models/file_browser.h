// The Open field's file picker, without GL: one folder's sub-folders and the files rendu opens, sorted as people
// expect (folders first, names without regard to case). The viewer draws it with ImGui's own widgets.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace app::viewer {

struct FileBrowserEntry {
    std::string name;
    bool is_folder = false;
};

struct FolderListing {
    std::filesystem::path folder;          // absolute
    std::vector<FileBrowserEntry> entries;  // ".." first unless at the root, then folders, then files
    std::string error;                     // why the folder could not be read; entries then hold ".." alone
};

// Whether rendu opens the file: a scene (.json) or a model (.obj, .gltf, .glb), by extension, in any case.
bool is_openable_file(const std::filesystem::path& path);

// Hidden entries (a leading dot) are left out.
FolderListing list_folder(const std::filesystem::path& folder);

}  // namespace app::viewer
