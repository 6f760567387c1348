// core::Model::relaxation: the LP relaxation of a MILP keeps columns, rows, objective and sense
// and drops integrality, SOS sets and indicators; the relaxations of small MIPLIB 3 instances,
// solved and certified, reach the catalogue's lp_relaxation values at the precision it gives.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <vector>
#include <fstream>
#include <sstream>
#include <string>

#include "core/model.hpp"
#include "core/mps.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/solver.hpp"

using namespace discern;

TEST_CASE("the relaxation of a model drops integrality, SOS sets and indicators only",
          "[lp][relaxation]") {
  core::Model m;
  m.setName("mix");
  m.setSense(core::ObjectiveSense::Maximize);
  m.setObjectiveConstant(2.5);
  const int x = m.addColumn("x", 0.0, 4.0, 1.0);
  const int y = m.addColumn("y", -1.0, 3.0, 2.0, core::VarType::Integer);
  const int z = m.addColumn("z", 0.0, 1.0, -1.0, core::VarType::Integer);
  m.addRow("r", -core::kInf, 5.0, {x, y}, {1.0, 1.0});
  m.addSos(core::SosType::One, "s", {x, y}, {1.0, 2.0});
  m.addIndicator("i", z, 1, 0.0, 1.0, {x}, {1.0});
  REQUIRE(m.isMip());
  const core::Model lp = m.relaxation();
  CHECK_FALSE(lp.isMip());
  CHECK(lp.numIntegers() == 0);
  CHECK(lp.sosSets().empty());
  CHECK(lp.indicators().empty());
  CHECK(lp.name() == m.name());
  CHECK(lp.sense() == m.sense());
  CHECK(lp.objectiveConstant() == m.objectiveConstant());
  CHECK(lp.columnNames() == m.columnNames());
  CHECK(lp.rowNames() == m.rowNames());
  CHECK(lp.colLower() == m.colLower());
  CHECK(lp.colUpper() == m.colUpper());
  CHECK(lp.cost() == m.cost());
  CHECK(lp.rowLower() == m.rowLower());
  CHECK(lp.rowUpper() == m.rowUpper());
  CHECK(lp.matrix().value == m.matrix().value);
  CHECK(m.numIntegers() == 2);  // the model itself is unchanged
  // The relaxation's optimum bounds the MILP's: max x + 2y - z + 2.5, x + y <= 5, x in [0, 4],
  // y in [-1, 3]: y = 3, x = 2, z = 0, objective 10.5.
  const lp::Result r = lp::solve(lp);
  REQUIRE(r.status == core::Status::Optimal);
  CHECK(r.objective == Approx(10.5));
}

TEST_CASE("LP relaxations of small MIPLIB 3 instances reach the catalogue's values",
          "[lp][relaxation][miplib]") {
  const std::filesystem::path dir = std::filesystem::path(DISCERN_DATA_DIR) / "miplib3";
  std::ifstream in(dir / "OPTIMA.txt");
  if (!in) {
    WARN("skipped, not found: " << (dir / "OPTIMA.txt").string());
    return;
  }
  // name -> lp_relaxation (the last field) and its number of decimals.
  std::map<std::string, std::string> catalogue;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string t; fields >> t;) f.push_back(t);
    if (f.size() >= 7) catalogue[f.front()] = f.back();
  }
  int checked = 0;
  for (const char* name : {"p0033", "flugpl", "egout", "enigma", "lseu", "stein27", "rgn", "mod008"}) {
    const auto it = catalogue.find(name);
    const std::filesystem::path file = dir / (std::string(name) + ".mps.gz");
    if (it == catalogue.end() || !std::filesystem::exists(file)) continue;
    INFO(name << ": catalogue " << it->second);
    const core::Model lp = core::readMps(file.string()).relaxation();
    const lp::Result r = lp::solve(lp);
    REQUIRE(r.status == core::Status::Optimal);
    const lp::CheckReport report = lp::checkResult(lp, r);
    INFO(report.summary());
    CHECK(report.ok);
    const std::string& text = it->second;
    const auto dot = text.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
    // One unit of the last decimal: the catalogue rounds or truncates (rgn: 48.7999 for 48.8).
    CHECK(std::abs(r.objective - std::stod(text)) <= std::pow(10.0, -decimals) * (1.0 + 1e-9));
    ++checked;
  }
  CHECK(checked == 8);
}
