// OBJ with its MTL: the bytes before the first NUL are the OBJ, the rest is written beside it as fuzz.mtl (the seed
// corpus's files name it in their mtllib line, tests/scripts/fuzz.sh).
#include "app/io/obj_loader.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes = fuzz::as_text(data, size);
    const std::size_t split = bytes.find('\0');
    const std::string_view obj = bytes.substr(0, split);
    fuzz::write_scratch_file("fuzz.mtl", split == std::string_view::npos ? std::string_view{} : bytes.substr(split + 1));
    fuzz::expect_clean([&] { app::parse_obj(obj, "fuzz.obj", fuzz::scratch_dir()); });
    return 0;
}
