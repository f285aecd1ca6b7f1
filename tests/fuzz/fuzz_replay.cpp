// The viewer's replay scripts (docs/viewer.md): frames, moves, drags, keys, scrolls, resizes, screenshots, drops.
#include "app/viewer/models/replay_script.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::expect_clean([&] { app::viewer::parse_replay(fuzz::as_text(data, size), "fuzz.replay"); });
    return 0;
}
