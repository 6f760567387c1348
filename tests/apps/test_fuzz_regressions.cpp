// Replays the inputs saved in fuzz/regressions/<target>/ through the same checks the libFuzzer
// targets run (fuzz/fuzz_<target>.hpp), so every finding of scripts/fuzz.sh stays fixed in the
// normal test suite. A file named reject-* must be rejected with core::InputError; a file named
// accept-* must be accepted, with every promise of the reader holding (the model's invariants,
// the MPS / JSON round trips). A broken promise throws fuzz::InvariantBroken; a crash, UB or a
// leak fails the test under scripts/sanitize.sh.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/fuzz_abstraction_json.hpp"
#include "fuzz/fuzz_highd_reader.hpp"
#include "fuzz/fuzz_inclusion_model_json.hpp"
#include "fuzz/fuzz_lp_format_reader.hpp"
#include "fuzz/fuzz_mps_reader.hpp"
#include "fuzz/fuzz_samples_csv.hpp"

namespace {

namespace fs = std::filesystem;
using Check = std::function<bool(const std::uint8_t*, std::size_t)>;

std::vector<std::uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Replays fuzz/regressions/<target>/*; returns the number of files replayed.
int replay(const std::string& target, const Check& check) {
  const fs::path dir = fs::path(DISCERN_TEST_DIR) / ".." / "fuzz" / "regressions" / target;
  if (!fs::is_directory(dir)) return 0;
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const bool accept = name.rfind("accept-", 0) == 0;
    const bool reject = name.rfind("reject-", 0) == 0;
    if (!accept && !reject) continue;
    const std::vector<std::uint8_t> bytes = readBytes(entry.path());
    INFO(target << "/" << name);
    CHECK(check(bytes.data(), bytes.size()) == accept);
    ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("fuzz findings of the MPS reader stay fixed") {
  CHECK(replay("fuzz_mps_reader", discern::fuzz::fuzzMpsReader) > 0);
}

TEST_CASE("fuzz findings of the LP format reader stay fixed") {
  CHECK(replay("fuzz_lp_format_reader", discern::fuzz::fuzzLpFormatReader) > 0);
}

TEST_CASE("fuzz findings of the sample CSV reader stay fixed") {
  CHECK(replay("fuzz_samples_csv", discern::fuzz::fuzzSamplesCsv) > 0);
}

TEST_CASE("fuzz findings of the abstraction JSON reader stay fixed") {
  CHECK(replay("fuzz_abstraction_json", discern::fuzz::fuzzAbstractionJson) > 0);
}

TEST_CASE("fuzz findings of the highD trajectory reader stay fixed") {
  CHECK(replay("fuzz_highd_reader", discern::fuzz::fuzzHighdReader) > 0);
}

TEST_CASE("fuzz findings of the inclusion model JSON reader stay fixed") {
  CHECK(replay("fuzz_inclusion_model_json", discern::fuzz::fuzzInclusionModelJson) > 0);
}
