/// \file fuzz_inclusion_model_json.cpp
/// libFuzzer entry point of the check in fuzz_inclusion_model_json.hpp.
#include "fuzz/fuzz_inclusion_model_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  discern::fuzz::fuzzInclusionModelJson(data, size);
  return 0;
}
