#include "raster/isa.h"

#include <cstdlib>
#include <cstring>

namespace raster {

namespace {

bool has_avx2() {
#if defined(RENDU_NO_AVX2)
    return false;
#elif defined(__x86_64__) || defined(__i386__)
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
    return false;
#endif
}

Isa detect() {
    const Isa best = has_avx2() ? Isa::Avx2 : Isa::Baseline;
    const char* forced = std::getenv("RENDU_ISA");
    if (forced != nullptr && std::strcmp(forced, "baseline") == 0) return Isa::Baseline;
    return best;
}

}  // namespace

Isa active_isa() {
    static const Isa isa = detect();
    return isa;
}

const char* isa_name(Isa isa) { return isa == Isa::Avx2 ? "avx2" : "baseline"; }

}  // namespace raster
