// Which instruction set the pipeline's hot loops run on, chosen once at start-up: one binary, built for baseline
// x86-64, still uses AVX2 where the processor has it. RENDU_ISA=baseline forces the portable path (the tests compare
// the two, which must draw the same bits).
#pragma once

namespace raster {

enum class Isa { Baseline, Avx2 };

// The processor's best supported path, or RENDU_ISA's choice (baseline | avx2) when it names one the processor has.
Isa active_isa();
const char* isa_name(Isa isa);

}  // namespace raster
