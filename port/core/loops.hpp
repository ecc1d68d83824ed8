// The per-particle loops of the model and the stepper, vectorised or not.
//
// Vectorised, each lane does the same IEEE operations in the same order as
// the scalar loop, so every number comes out the same. What may change is
// which operand the compiler puts first in an add or multiply, and so which
// of two NaN operands comes out: the processor returns the first. That is
// invisible while all NaNs are one NaN, the processor's default (sign set),
// which is all that arithmetic without ABS can make; but ABS clears the
// sign, and libf2c prints the sign ('-nan', 'nan'). So a loop whose NaNs may
// differ stays scalar, where the compiler orders operands as it does for
// the f2c build of the program (checked by tests/crosscheck on generated
// decks). GCC vectorises only the loops marked omp simd: the core is built
// with -fopenmp-simd (no OpenMP runtime) and without the auto-vectoriser.
//
// The build targets any x86-64, whose vectors are SSE2's two doubles or
// four floats. Where the processor has AVX2, the stepper's vectorised loops
// run a second copy compiled for it (stepper.hpp), twice as wide: AVX's add,
// multiply, divide and sqrt are the same correctly rounded IEEE operations
// lane by lane, and with -ffp-contract=off nothing becomes an FMA, so the
// numbers are the same to the bit (tests/core/threads_test.cpp compares
// the two; bench/compare the printouts against gfortran's). The choice is
// made at run time, once: no -march in the build.
#pragma once

#include <cstddef>

namespace solwave::core {

// Calls body(i) for i = first .. last-1, in vector lanes when vectorise.
template <bool vectorise, class Body>
inline void for_each_particle(std::size_t first, std::size_t last, Body body) {
  if constexpr (vectorise) {
#pragma omp simd
    for (std::size_t i = first; i < last; ++i) body(i);
  } else {
    for (std::size_t i = first; i < last; ++i) body(i);
  }
}

// Whether the processor and the operating system run AVX2 code.
inline bool avx2_available() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool available = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return available;
#else
  return false;
#endif
}

}  // namespace solwave::core
