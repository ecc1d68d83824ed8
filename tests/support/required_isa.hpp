// A test of code the processor picks at run time (the F10.5 fields' AVX2
// and AVX-512 paths, the stepper's AVX2 and AVX-512 copies) runs each path
// the processor has and skips visibly, with the reason, each one it lacks.
// SOLWAVE_REQUIRE_ISA in the environment, a comma-separated list of the
// paths a machine must run (avx2, avx512; CI's machine has both), turns
// such a skip into a failure, as SOLWAVE_REQUIRE_REFERENCES does for a
// missing tool: a path that never ran must not end green.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <string_view>

namespace solwave::test {

// Whether SOLWAVE_REQUIRE_ISA names path ("avx2", "avx512").
inline bool isa_required(std::string_view path) {
  const char* list = std::getenv("SOLWAVE_REQUIRE_ISA");
  if (!list) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    if (rest.substr(0, comma) == path) return true;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return false;
}

}  // namespace solwave::test

// SOLWAVE_SKIP_WITHOUT_ISA("avx512", available): when the processor lacks
// the path, skips the test saying so, or fails it where the path is
// required.
#define SOLWAVE_SKIP_WITHOUT_ISA(path, available)                                              \
  do {                                                                                         \
    if (!(available)) {                                                                        \
      if (::solwave::test::isa_required(path))                                                 \
        FAIL() << "this processor lacks " << (path) << ", which SOLWAVE_REQUIRE_ISA requires"; \
      else GTEST_SKIP() << "this processor lacks " << (path) << ": its path is not run";       \
    }                                                                                          \
  } while (0)
