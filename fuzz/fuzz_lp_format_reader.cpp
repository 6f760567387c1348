/// \file fuzz_lp_format_reader.cpp
/// libFuzzer entry point of the check in fuzz_lp_format_reader.hpp.
#include "fuzz/fuzz_lp_format_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  discern::fuzz::fuzzLpFormatReader(data, size);
  return 0;
}
