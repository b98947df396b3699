#pragma once
// VFO_AVX_CLONES before a function definition builds it twice, chosen at load time: AVX (four
// double lanes) where the CPU has it, SSE2 otherwise. AVX without FMA performs the same IEEE
// operations per lane and GCC keeps the order of floating-point sums (no -ffast-math), so both
// builds give the same bits (tests/cpp/plant: FrictionField, Mtv3Plant). GCC on x86-64 only:
// clang 14 leaves member functions with target_clones unresolved at link time (the fuzz build).
// Functions a clone calls are compiled into it only when inlined (VFO_INLINE_INTO_CLONES).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define VFO_AVX_CLONES __attribute__((target_clones("avx", "default")))
#define VFO_INLINE_INTO_CLONES inline __attribute__((always_inline))
#else
#define VFO_AVX_CLONES
#define VFO_INLINE_INTO_CLONES inline
#endif
