// rendu's own PPM reader (P3 and P6, maxval up to 65535).
#include "app/io/image_io.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::expect_clean([&] { app::decode_ppm(fuzz::as_text(data, size), "fuzz.ppm"); });
    return 0;
}
