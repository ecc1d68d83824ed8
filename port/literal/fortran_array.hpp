// DIMENSION X(510) and V(510,2) as the translation uses them: 1-based,
// column-major like FORTRAN, and checked, so that a subscript the program
// would have taken outside its array is an error, not undefined behaviour.
// The translation guards every such subscript before it is used (see
// solwave_literal.cpp); the check here is the backstop.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

namespace solwave::literal {

[[noreturn]] inline void subscript_fault(const char* array, int subscript) {
  throw std::out_of_range("subscript " + std::to_string(subscript) + " outside DIMENSION of " +
                          array);
}

template <typename T, int N>
class Array1 {
 public:
  explicit Array1(const char* name) : name_(name) {}
  T& operator()(int i) {
    if (i < 1 || i > N) subscript_fault(name_, i);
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
    if (i < 1 || i > N) subscript_fault(name_, i);
    if (j < 1 || j > M) subscript_fault(name_, j);
    return data_[(j - 1) * N + (i - 1)];
  }

 private:
  const char* name_;
  std::array<T, N * M> data_{};
};

}  // namespace solwave::literal
