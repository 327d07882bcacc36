// SHADELAB_MULTIVERSIONED before a function compiles it three times, for AVX-512
// (x86-64-v4), AVX2 + FMA (x86-64-v3) and baseline x86-64, and the dynamic loader
// picks the widest the CPU runs (GCC function multi-versioning): the binary stays
// portable to any x86-64, never tied to the build machine's CPU.
//
// Not under ThreadSanitizer: the loader calls the clone's resolver before the TSan
// runtime exists, and the resolver's instrumentation then crashes at start-up.
// Not with clang (the fuzz build): clang 14 cannot clone function templates.
#pragma once

#if defined(__x86_64__) && !defined(__SANITIZE_THREAD__) && !defined(__clang__)
#define SHADELAB_MULTIVERSIONED [[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")]]
#else
#define SHADELAB_MULTIVERSIONED
#endif
