// Scene JSON: the 2D primitives and the 3D keys (meshes, builtins, checker textures, camera, light, settings).
// Relative file names resolve in the scratch folder, where nothing is.
#include "app/io/scene_json.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::expect_clean([&] { app::parse_scene(fuzz::as_text(data, size), (fuzz::scratch_dir() / "fuzz.json").string()); });
    return 0;
}
