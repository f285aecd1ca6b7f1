#include "app/viewer/models/replay_player.h"

namespace app::viewer {

std::vector<ReplayEvent> ReplayPlayer::take_due(int frame) {
    std::vector<ReplayEvent> due;
    while (!events_.empty() && events_.front().frame <= frame) {
        const ReplayEvent& e = due.emplace_back(events_.front());
        events_.pop_front();
        switch (e.kind) {
            case ReplayEvent::Kind::Move: mouse_.position = e.position; break;
            case ReplayEvent::Kind::Press:
            case ReplayEvent::Kind::Release: mouse_.down[static_cast<std::size_t>(e.button)] = e.kind == ReplayEvent::Kind::Press; break;
            case ReplayEvent::Kind::Scroll: mouse_.wheel += e.scroll; break;
            default: break;
        }
    }
    return due;
}

float ReplayPlayer::take_wheel() {
    const float wheel = mouse_.wheel;
    mouse_.wheel = 0.0f;
    return wheel;
}

}  // namespace app::viewer
