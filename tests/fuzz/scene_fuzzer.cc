// libFuzzer entry point of placegrasp::fuzz::FuzzScene (tests/fuzz/fuzz_targets.h).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  return placegrasp::fuzz::FuzzScene(data, size);
}
