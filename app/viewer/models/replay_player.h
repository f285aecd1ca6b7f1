// Plays a replay script (replay_script.h) frame by frame, and keeps the mouse as the script left it: once a script
// moves the mouse, the panels see the replayed pointer, buttons and wheel, not the real one. GL-free.
#pragma once

#include "app/viewer/models/replay_script.h"

#include <array>
#include <deque>
#include <optional>
#include <vector>

namespace app::viewer {

struct ReplayedMouse {
    std::optional<glm::vec2> position;  // empty until the script moves the mouse
    std::array<bool, 3> down{};         // left, right, middle
    float wheel = 0.0f;                 // notches since the last take_wheel()
};

class ReplayPlayer {
public:
    ReplayPlayer() = default;
    explicit ReplayPlayer(const std::vector<ReplayEvent>& events) : events_(events.begin(), events.end()) {}

    // The events due before frame `frame` is drawn, in order; the replayed mouse follows them.
    std::vector<ReplayEvent> take_due(int frame);
    bool done() const { return events_.empty(); }

    const ReplayedMouse& mouse() const { return mouse_; }
    // The wheel notches to hand to the panels this frame; later frames start from zero.
    float take_wheel();

private:
    std::deque<ReplayEvent> events_;
    ReplayedMouse mouse_;
};

}  // namespace app::viewer
