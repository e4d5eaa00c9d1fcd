// libFuzzer entry point of placegrasp::fuzz::FuzzGraspsCsv (tests/fuzz/fuzz_targets.h).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  return placegrasp::fuzz::FuzzGraspsCsv(data, size);
}
