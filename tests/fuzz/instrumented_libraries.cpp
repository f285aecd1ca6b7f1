// The fuzz tree's stb_image, stb_image_write and tinygltf, compiled from Debian's own headers (libstb-dev,
// libtinygltf-dev) with the fuzzer's coverage and the sanitizers, instead of linking libstb.so and libtinygltf.so: so
// the fuzzer is guided through their parsers, and AddressSanitizer checks their reads as well as rendu's.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_write.h>

// tinygltf includes the stb headers again: their implementations are compiled once, above.
#undef STB_IMAGE_IMPLEMENTATION
#undef STB_IMAGE_WRITE_IMPLEMENTATION
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
