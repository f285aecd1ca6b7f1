// PNG and JPEG through stb_image (compiled here from Debian's header, instrumented: instrumented_libraries.cpp), with
// rendu's signature and size checks before stb allocates. Inputs that declare more than 4 Mpixels are skipped: an
// image that large is slow to decode by nature, not by a bug (limits.sh checks the size limit itself).
#include "app/io/image_io.h"
#include "fuzz_support.h"

#include <stb_image.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes = fuzz::as_text(data, size);
    bool large = false;
    fuzz::expect_clean([&] {
        app::check_declared_size(bytes, "fuzz.png");  // a PNG or JPEG: stb's header readers for the rest are not rendu's
        int width = 0, height = 0, channels = 0;
        large = stbi_info_from_memory(data, static_cast<int>(size), &width, &height, &channels) && static_cast<long>(width) * height > (1L << 22);
    });
    if (!large) fuzz::expect_clean([&] { app::decode_image(bytes, "fuzz.png"); });
    return 0;
}
