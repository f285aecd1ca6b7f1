// Which instruction set the pipeline's hot loops run on, chosen once at start-up: one binary, built for baseline
// x86-64, still uses AVX2 where the processor has it. RENDU_ISA=baseline forces the portable path (the tests compare
// the two, which must draw the same bits).
#pragma once

// The tile back end and the texture lanes are compiled as one flattened function per path, which is what makes them
// fast and what makes them slow to build. The sanitizer trees define RENDU_NO_FLATTEN and leave inlining to the
// compiler: the same code, checked, in a fraction of the build time.
#if defined(RENDU_NO_FLATTEN)
#define RENDU_FLATTEN
#else
#define RENDU_FLATTEN __attribute__((flatten))
#endif
// The baseline copy of the back end is the fallback for processors without AVX2: the compiler's own inlining serves it
// at a third of the build time (docs/build.md has the figures). RENDU_FLATTEN_BASELINE_COPY flattens it too.
#if defined(RENDU_FLATTEN_BASELINE_COPY)
#define RENDU_FLATTEN_BASELINE RENDU_FLATTEN
#else
#define RENDU_FLATTEN_BASELINE
#endif

namespace raster {

enum class Isa { Baseline, Avx2 };

// The processor's best supported path, or RENDU_ISA's choice (baseline | avx2) when it names one the processor has.
// A build with RENDU_NO_AVX2 (the robustness trees: one ISA, built in half the time) has the baseline path alone.
Isa active_isa();
const char* isa_name(Isa isa);

}  // namespace raster
