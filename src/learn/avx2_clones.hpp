#pragma once
// SCOUT_AVX2_CLONES: an AVX2 copy of a hot function compiled beside the
// baseline one and picked by the CPU at load time. Left out under
// ThreadSanitizer: the copies' resolver runs while the program is being
// relocated, before the sanitizer's runtime is up, and its instrumented entry
// crashes there (every test executable that links it died at start).

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_THREAD__)
#define SCOUT_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SCOUT_AVX2_CLONES
#endif
