// The handout's pictures as the asset scenes that draw them, by section and figure, for the viewer's Handout panel
// (docs/handout.md answers each question with the same scenes).
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>

namespace app::viewer {

struct HandoutScene {
    const char* section;           // "§3 Lines"
    const char* caption;           // what the picture shows, with the handout's figure number where it has one
    const char* file;              // in assets/scenes/
    bool needs_handout_data;       // names the handout's own files (dino.obj, dino.ppm, ...), which rendu does not ship
};

// In the handout's order; every scene of assets/scenes/ once.
std::span<const HandoutScene> handout_scenes();

// assets/scenes/ where this rendu finds it: installed beside the executable (../share/rendu/assets/scenes), else
// the source tree it was built from; nullopt when neither is there.
std::optional<std::filesystem::path> asset_scenes_dir();

// What to tell the user when a scene that needs the handout's data did not load: `error` and how to give the data.
std::string missing_handout_data_message(const std::string& error);

}  // namespace app::viewer
