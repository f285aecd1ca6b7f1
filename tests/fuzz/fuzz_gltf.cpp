// glTF and GLB through tinygltf and rendu's validation of what it returns (accessors, buffer views, indices,
// materials, cameras). Bytes that start with the GLB magic are written as a .glb, others as a .gltf.
#include "app/io/gltf_loader.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes = fuzz::as_text(data, size);
    const bool glb = bytes.substr(0, 4) == "glTF";
    const std::filesystem::path path = fuzz::write_scratch_file(glb ? "fuzz.glb" : "fuzz.gltf", bytes);
    fuzz::expect_clean([&] { app::load_gltf(path); });
    return 0;
}
