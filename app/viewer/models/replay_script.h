// Input replay for the viewer (--replay FILE): a text script of mouse, key and window events, each tagged with the
// frame it happens at, so that tests and demos drive the viewer deterministically through the same input path as a
// user. The format is in docs/viewer.md; this parser has no window or GL dependency.
#pragma once

#include <glm/vec2.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace app::viewer {

enum class MouseButton { Left = 0, Right = 1, Middle = 2 };

struct ReplayEvent {
    enum class Kind { Move, Press, Release, Scroll, Key, Resize, Iconify, Restore, Screenshot, Drop, Quit };
    int frame = 1;                 // applied before frame `frame` is drawn (frames count from 1)
    Kind kind = Kind::Move;
    glm::vec2 position{0.0f};      // Move: window coordinates, y down
    MouseButton button = MouseButton::Left;
    float scroll = 0.0f;           // Scroll: wheel notches, > 0 away from the user (zoom in)
    std::string key;               // Key: "A".."Z", "0".."9", or ESCAPE, SPACE, TAB, ENTER
    glm::ivec2 size{0};            // Resize: window size
    std::string path;              // Screenshot: PNG file; Drop: the file dropped on the window
};

// Events in the order they happen (by frame, then by line). `drag` lines expand into move, press, moves, release.
// Throws InputError naming the file and line.
std::vector<ReplayEvent> parse_replay(std::string_view text, const std::string& name);
std::vector<ReplayEvent> load_replay(const std::filesystem::path& path);

}  // namespace app::viewer
