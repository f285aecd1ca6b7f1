// PNG and JPEG through stb_image (compiled here from Debian's header, instrumented: instrumented_libraries.cpp), with
// rendu's size limit before stb allocates.
#include "app/image_io.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::expect_clean([&] { app::decode_image(fuzz::as_text(data, size), "fuzz.png"); });
    return 0;
}
