/// \file fuzz_samples_csv.cpp
/// libFuzzer entry point of the check in fuzz_samples_csv.hpp.
#include "fuzz/fuzz_samples_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  discern::fuzz::fuzzSamplesCsv(data, size);
  return 0;
}
