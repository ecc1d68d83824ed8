// One libFuzzer executable per target of targets/targets.hpp; CMake names
// the target with SOLWAVE_FUZZ_TARGET.
#include "fuzz/targets/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return solwave::fuzz::SOLWAVE_FUZZ_TARGET(data, size);
}
