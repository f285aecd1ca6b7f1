#include "app/viewer/models/replay_script.h"

#include "app/scene/error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace app::viewer {
namespace {

constexpr int kMaxFrame = 10'000'000;
constexpr int kDefaultDragFrames = 10;

class LineReader {
public:
    LineReader(const std::string& line, std::string where) : in_(line), where_(std::move(where)) {}

    [[noreturn]] void fail(const std::string& problem) const { throw InputError(where_ + ": " + problem); }
    bool at_end() {
        in_ >> std::ws;
        return in_.eof();
    }
    std::string word(const char* what) {
        std::string w;
        if (!(in_ >> w)) fail(std::string("expected ") + what);
        return w;
    }
    float number(const char* what) {
        const std::string w = word(what);
        try {
            std::size_t used = 0;
            const float v = std::stof(w, &used);
            if (used == w.size() && std::isfinite(v)) return v;
        } catch (const std::exception&) {
        }
        fail(std::string("expected ") + what + ", got '" + w + "'");
    }
    int integer(const char* what, int lo, int hi) {
        const float v = number(what);
        // The range first: casting a float beyond long's range is undefined (the fuzzer found 1e32).
        if (v < static_cast<float>(lo) || v > static_cast<float>(hi) || v != std::trunc(v))
            fail(std::string(what) + " must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
        return static_cast<int>(v);
    }
    MouseButton button() {
        const std::string w = word("a mouse button (left, right or middle)");
        if (w == "left") return MouseButton::Left;
        if (w == "right") return MouseButton::Right;
        if (w == "middle") return MouseButton::Middle;
        fail("unknown mouse button '" + w + "' (expected left, right or middle)");
    }
    void finish() {
        if (!at_end()) fail("unexpected '" + word("") + "' at the end of the line");
    }

private:
    std::istringstream in_;
    std::string where_;
};

std::string key_name(LineReader& reader) {
    std::string key = reader.word("a key name");
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char ch) { return static_cast<char>(std::toupper(ch)); });
    const bool single = key.size() == 1 && std::isalnum(static_cast<unsigned char>(key[0]));
    if (!single && key != "ESCAPE" && key != "SPACE" && key != "TAB" && key != "ENTER")
        reader.fail("unknown key '" + key + "' (expected a letter, a digit, escape, space, tab or enter)");
    return key;
}

}  // namespace

std::vector<ReplayEvent> parse_replay(std::string_view text, const std::string& name) {
    std::vector<ReplayEvent> events;
    std::istringstream lines{std::string(text)};
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
        if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        LineReader r(line, name + ":" + std::to_string(number));
        if (r.at_end()) continue;
        ReplayEvent e;
        e.frame = r.integer("a frame number", 1, kMaxFrame);
        const std::string command = r.word("a command");
        using Kind = ReplayEvent::Kind;
        if (command == "move") {
            e.kind = Kind::Move;
            e.position.x = r.number("x");
            e.position.y = r.number("y");
        } else if (command == "press" || command == "release") {
            e.kind = command == "press" ? Kind::Press : Kind::Release;
            e.button = r.button();
        } else if (command == "scroll") {
            e.kind = Kind::Scroll;
            e.scroll = r.number("wheel notches");
        } else if (command == "key") {
            e.kind = Kind::Key;
            e.key = key_name(r);
        } else if (command == "resize") {
            e.kind = Kind::Resize;
            e.size.x = r.integer("a width", 1, 16384);
            e.size.y = r.integer("a height", 1, 16384);
        } else if (command == "iconify" || command == "restore" || command == "quit") {
            e.kind = command == "iconify" ? Kind::Iconify : command == "restore" ? Kind::Restore : Kind::Quit;
        } else if (command == "screenshot" || command == "drop") {
            e.kind = command == "screenshot" ? Kind::Screenshot : Kind::Drop;
            e.path = r.word("a file name");
        } else if (command == "drag") {
            const MouseButton button = r.button();
            const glm::vec2 from{r.number("x0"), r.number("y0")};
            const glm::vec2 to{r.number("x1"), r.number("y1")};
            const int steps = r.at_end() ? kDefaultDragFrames : r.integer("a frame count", 1, 10000);
            r.finish();
            // The press comes one frame after the first move, as with a real mouse: the UI has then seen where the
            // cursor is and knows whether the press is its own.
            if (e.frame > kMaxFrame - steps - 2) r.fail("drag ends past the last frame");
            auto event = [&](int frame, Kind kind) {
                ReplayEvent made;
                made.frame = frame;
                made.kind = kind;
                made.button = button;
                return made;
            };
            events.push_back(event(e.frame, Kind::Move));
            events.back().position = from;
            events.push_back(event(e.frame + 1, Kind::Press));
            for (int i = 1; i <= steps; ++i) {
                const float t = static_cast<float>(i) / static_cast<float>(steps);
                events.push_back(event(e.frame + 1 + i, Kind::Move));
                events.back().position = from + t * (to - from);
            }
            events.push_back(event(e.frame + steps + 2, Kind::Release));
            continue;
        } else {
            r.fail("unknown command '" + command +
                   "' (expected move, press, release, drag, scroll, key, resize, iconify, restore, screenshot, drop or quit)");
        }
        r.finish();
        events.push_back(std::move(e));
    }
    std::stable_sort(events.begin(), events.end(), [](const ReplayEvent& a, const ReplayEvent& b) { return a.frame < b.frame; });
    return events;
}

std::vector<ReplayEvent> load_replay(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path.string() + ": cannot open the replay script");
    std::ostringstream text;
    text << file.rdbuf();
    return parse_replay(text.str(), path.string());
}

}  // namespace app::viewer
