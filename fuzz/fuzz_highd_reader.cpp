/// \file fuzz_highd_reader.cpp
/// libFuzzer entry point of the check in fuzz_highd_reader.hpp.
#include "fuzz/fuzz_highd_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  discern::fuzz::fuzzHighdReader(data, size);
  return 0;
}
