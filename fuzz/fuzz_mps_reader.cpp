/// \file fuzz_mps_reader.cpp
/// libFuzzer entry point of the check in fuzz_mps_reader.hpp.
#include "fuzz/fuzz_mps_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  discern::fuzz::fuzzMpsReader(data, size);
  return 0;
}
