/// \file fuzz_abstraction_json.cpp
/// libFuzzer entry point of the check in fuzz_abstraction_json.hpp.
#include "fuzz/fuzz_abstraction_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  discern::fuzz::fuzzAbstractionJson(data, size);
  return 0;
}
