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

}  // namespace solwave::core
