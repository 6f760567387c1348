// The solution file of `discern solve -o`: every value written round-trips to the solver's
// double, and a column whose answer is its bound 0 is written as an exact 0 (no marker value of
// the simplex, such as the 1e-50 that stands for a cancelled entry in a listed vector, leaks
// into the answer).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "apps/solution_writer.hpp"
#include "core/mps.hpp"
#include "lp/solver.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

std::map<std::string, std::string> readValues(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, std::string> values;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, value;
    fields >> name >> value;
    values[name] = value;
  }
  return values;
}

}  // namespace

TEST_CASE("solution file: exact zeros at bounds, values round-trip", "[apps][solution]") {
  using namespace discern;
  const core::Model model = core::readMps(std::string(DISCERN_TEST_DIR) + "/../data/demo.mps");
  // The demo's optimum, by hand (data/demo.mps): x1 = 4, x2 = 6, x3 = 0 (at its lower bound),
  // x4 = -3. The scaled solve is where the marker leaked (x3 = 2e-50).
  const auto options = GENERATE(as<std::string>{}, "default", "no-presolve", "product-form");
  lp::Options o;
  if (options == "no-presolve") o.presolve = false;
  if (options == "product-form") o.basis_update = lp::BasisUpdate::ProductForm;
  INFO("options: " << options);
  const lp::Result r = lp::solve(model, o);
  REQUIRE(r.status == core::Status::Optimal);
  REQUIRE(r.x.size() == 4);
  CHECK(r.x[2] == 0.0);
  const test::TempDir dir("solution_writer");
  std::filesystem::create_directories(dir.path());
  const std::string path = dir.path() + "/demo.sol";
  apps::writeSolutionFile(path, "demo.mps", model, r.status, r.objective, r.x);
  const auto values = readValues(path);
  REQUIRE(values.size() == 4);
  CHECK(values.at("X3") == "0");
  for (int j = 0; j < model.numColumns(); ++j) {
    const std::string& text = values.at(model.columnNames()[j]);
    CHECK(std::stod(text) == r.x[j]);  // round trip exact
  }
  CHECK(std::stod(values.at("X1")) == Approx(4.0).epsilon(1e-12));
  CHECK(std::stod(values.at("X4")) == Approx(-3.0).epsilon(1e-12));
}
