// Included before every C++ source (-include, CMakeLists.txt) when the compiler is GCC 12: two of
// its headers carry false positives that GCC reports in whichever project function inlines them,
// so -isystem does not keep them out. The headers are read here first, under a diagnostic pragma,
// so that only warnings whose innermost location lies in them are silenced; the same warning in
// project code is still reported.
#pragma once
#pragma GCC diagnostic push
// GCC bug 105593: the _mm*_undefined_* intrinsics initialise a variable with itself on purpose
// (a "don't care" operand), and every AVX-512 intrinsic built on them, inlined from Eigen under
// -march=native, reports "'__Y' may be used uninitialized" (Debian 12's GCC 12.2 has it).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif
#pragma GCC diagnostic pop
#pragma GCC diagnostic push
// GCC bugs 105329 and 105651: `"text" + std::string` inlines to a memcpy inside char_traits that
// GCC 12 at -O2/-O3 reports as overlapping by 2^63 bytes (-Wrestrict).
#pragma GCC diagnostic ignored "-Wrestrict"
#include <string>
#pragma GCC diagnostic pop
