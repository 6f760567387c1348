// The solver's own Farkas test (lp/farkas_check.hpp) and the LPs that call for it.
// References: the independent certificate checker (lp/certificate_checker.hpp) and CLP's
// answer on the fixture file of tiny coefficients (optimal, i.e. feasible).
#include "lp/farkas_check.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/mps.hpp"
#include "lp/certificate_checker.hpp"
#include "lp/scaling.hpp"
#include "lp/solver.hpp"

using namespace discern;

namespace {

/// A random LP that is infeasible by construction for a known y: rows a_i^T x >= b_i for
/// i < m-1 and the last row -(sum of them) x >= -(sum of b) + gap with gap > 0. With
/// `copies` > 0, the first `copies` rows are repeated as -2 a_i^T x <= -2 b_i + 1 (parallel rows,
/// looser than the originals: presolve removes them).
core::Model infeasibleModel(std::mt19937& rng, int m, int n, double gap, int copies = 0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  core::Model model;
  for (int j = 0; j < n; ++j) model.addColumn("x" + std::to_string(j), -10.0, 10.0, u(rng));
  std::vector<double> sum(n, 0.0);
  double bsum = 0.0;
  std::vector<int> cols(n);
  for (int j = 0; j < n; ++j) cols[j] = j;
  for (int i = 0; i + 1 < m; ++i) {
    std::vector<double> a(n);
    for (int j = 0; j < n; ++j) sum[j] += (a[j] = u(rng));
    const double b = u(rng);
    bsum += b;
    model.addRow("r" + std::to_string(i), b, core::kInf, cols, a);
    if (i < copies) {
      for (double& v : a) v *= -2.0;
      model.addRow("copy" + std::to_string(i), -core::kInf, -2.0 * b + 1.0, cols, a);
    }
  }
  // sum_i a_i^T x >= bsum from the rows above; this row asks sum_i a_i^T x <= bsum - gap.
  model.addRow("last", -core::kInf, bsum - gap, cols, sum);
  return model;
}

}  // namespace

TEST_CASE("the Farkas margin agrees with the certificate checker's", "[farkas]") {
  std::mt19937 rng(11);
  int infeasible = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const core::Model model = infeasibleModel(rng, 2 + trial % 5, 2 + trial % 4, 0.5);
    const lp::Result r = lp::solve(model);
    REQUIRE(r.status == core::Status::Infeasible);
    ++infeasible;
    const lp::CheckReport rep = lp::checkResult(model, r);
    REQUIRE(rep.ok);
    const double margin = lp::farkasMargin(lp::LpProblem::fromModel(model), r.farkas_row);
    CHECK(margin == Approx(rep.farkas_margin).epsilon(1e-9).margin(1e-12));
    CHECK(margin > 1e-9);
    // A perturbed y that is no certificate fails: flipping its sign makes lower < upper.
    std::vector<double> flipped = r.farkas_row;
    for (double& v : flipped) v = -v;
    CHECK(!(lp::farkasMargin(lp::LpProblem::fromModel(model), flipped) > 1e-9));
  }
  CHECK(infeasible == 100);
}

TEST_CASE("weight on an infinite bound or a zero vector is no certificate", "[farkas]") {
  core::Model model;
  const int x = model.addColumn("x", 0.0, core::kInf, 0.0);
  model.addRow("r", 1.0, core::kInf, {x}, {1.0});  // x >= 1: feasible
  const lp::LpProblem p = lp::LpProblem::fromModel(model);
  CHECK(lp::farkasMargin(p, {0.0}) == -std::numeric_limits<double>::infinity());
  // y = 1: lower = 1, z = 1 towards x's upper bound +inf: no proof.
  CHECK(lp::farkasMargin(p, {1.0}) == -std::numeric_limits<double>::infinity());
  // y = -1: puts weight on the row's upper bound +inf: no proof.
  CHECK(lp::farkasMargin(p, {-1.0}) == -std::numeric_limits<double>::infinity());
}

// A feasible LP relaxation of a discrimination MILP with coefficients down to 4e-36 beside
// entries of order 300. Scale factors taken from every entry would reach 1e18 (the scaled
// column bounds 1e17), where the dual ratio test finds no pivot above pivot_tol and a Farkas
// row the checker rejects is all that is left. CLP and the unscaled solve find it feasible.
TEST_CASE("an LP with 1e-36 coefficients is solved, not declared infeasible", "[farkas][scaling]") {
  const core::Model model =
      core::readMps(std::string(DISCERN_TEST_DIR) + "/lp/data/tiny_coefficients_feasible.mps");
  for (bool scale : {false, true})
    for (bool presolve : {false, true}) {
      lp::Options opt;
      opt.scale = scale;
      opt.presolve = presolve;
      const lp::Result r = lp::solve(model, opt);
      INFO("scale " << scale << " presolve " << presolve);
      REQUIRE(r.status == core::Status::Optimal);
      CHECK(lp::checkResult(model, r).ok);
    }
  // The scale factors stay moderate: tiny entries take no part in the statistics.
  const lp::Scaling s = lp::Scaling::compute(lp::LpProblem::fromModel(model));
  for (double f : s.row) CHECK((f <= 1e6 && f >= 1e-6));
  for (double f : s.col) CHECK((f <= 1e6 && f >= 1e-6));
}

// An infeasible reduced LP answers for the full one: its Farkas row, postsolved, is the full
// LP's certificate, with no second solve of the full LP.
TEST_CASE("infeasibility found on the presolved LP is certified by its postsolved Farkas row",
          "[farkas][presolve]") {
  std::mt19937 rng(29);
  for (int trial = 0; trial < 20; ++trial) {
    // Odd trials: parallel copies of 10 rows for presolve to remove.
    const core::Model model = infeasibleModel(rng, 30, 25, 0.5, trial % 2 == 1 ? 10 : 0);
    lp::Options off;
    off.presolve = false;
    const lp::Result plain = lp::solve(model, off);
    const lp::Result pre = lp::solve(model);
    INFO("trial " << trial << ": iterations " << plain.iterations << " without presolve, "
                  << pre.iterations << " with");
    REQUIRE(plain.status == core::Status::Infeasible);
    REQUIRE(pre.status == core::Status::Infeasible);
    CHECK(lp::checkResult(model, pre).ok);
    CHECK(lp::checkResult(model, plain).ok);
    if (trial % 2 == 0) CHECK(pre.iterations == plain.iterations);  // nothing to remove
  }
}
