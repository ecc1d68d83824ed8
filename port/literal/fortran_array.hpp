// DIMENSION X(510) and V(510,2) as the translation uses them: 1-based,
// column-major like FORTRAN, and checked, so that a subscript the program
// would have taken outside its array is an error, not undefined behaviour.
// The translation guards every such subscript before it is used (see
// solwave_literal.cpp); the check here is the backstop. It is one unsigned
// comparison per subscript, i-1 < N, with the fault out of line, so that
// the loops of the translation stay within a few instructions of the
// unchecked gfortran build (bench/compare).
#pragma once

#include <array>
#include <stdexcept>
#include <string>

namespace solwave::literal {

[[noreturn, gnu::cold, gnu::noinline]] inline void subscript_fault(const char* array,
                                                                   int subscript) {
  throw std::out_of_range("subscript " + std::to_string(subscript) + " outside DIMENSION of " +
                          array);
}

// 1 <= i <= N, as one comparison: i-1 wraps round to a large unsigned
// number when i < 1.
template <int N>
constexpr bool in_range(int i) {
  return static_cast<unsigned>(i) - 1u < static_cast<unsigned>(N);
}

template <typename T, int N>
class Array1 {
 public:
  explicit Array1(const char* name) : name_(name) {}
  T& operator()(int i) {
    if (!in_range<N>(i)) [[unlikely]]
      subscript_fault(name_, i);
    return data_[i - 1];
  }

 private:
  const char* name_;
  std::array<T, N> data_{};  // FORTRAN static storage starts as zeros
};

template <typename T, int N, int M>
class Array2 {
 public:
  explicit Array2(const char* name) : name_(name) {}
  T& operator()(int i, int j) {
    if (!in_range<N>(i)) [[unlikely]]
      subscript_fault(name_, i);
    if (!in_range<M>(j)) [[unlikely]]
      subscript_fault(name_, j);
    return data_[(j - 1) * N + (i - 1)];
  }

 private:
  const char* name_;
  std::array<T, N * M> data_{};
};

}  // namespace solwave::literal
