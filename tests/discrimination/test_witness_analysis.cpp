// What sets T (witness_analysis.hpp): the tight families of hand-built trajectories counted by
// hand, and the witness of T - 1 of solved pairs checked against every constraint of both
// models directly (regions, dynamics with the noise box, coupled outputs).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "discrimination/detectability.hpp"
#include "discrimination/witness_analysis.hpp"
#include "test_models.hpp"

using namespace discern;
using namespace discern::discrimination;
using discern::test::cartModel;
using discern::test::scalarModel;

namespace {

/// Every constraint of the common behaviour (x^a, x^b) holds within tol.
bool isCommonBehaviour(const InclusionModel& a, const Matrix& xa, const InclusionModel& b, const Matrix& xb,
                       double tol) {
  auto copyHolds = [&](const InclusionModel& m, const Matrix& x) {
    for (long t = 0; t < x.rows(); ++t) {
      bool some = false;
      for (const StateRegion& r : m.regions) {
        const Vector xt = x.row(t).transpose();
        if (((r.S * xt - r.beta).array() > tol).any()) continue;
        if (t + 1 < x.rows()) {
          const Vector next = x.row(t + 1).transpose();
          if (((next - (r.A_up * xt + r.h_up + m.W.hi)).array() > tol).any()) continue;
          if ((((r.A_lo * xt + r.h_lo + m.W.lo) - next).array() > tol).any()) continue;
        }
        some = true;
      }
      if (!some) return false;
    }
    return true;
  };
  for (long t = 0; t < xa.rows(); ++t) {
    const Vector d = a.C * xa.row(t).transpose() - b.C * xb.row(t).transpose();
    if (((d - (b.V.hi - a.V.lo)).array() > tol).any() || (((b.V.lo - a.V.hi) - d).array() > tol).any()) return false;
  }
  return copyHolds(a, xa) && copyHolds(b, xb);
}

}  // namespace

TEST_CASE("witness analysis: tight families of hand-built trajectories", "[detect][witness]") {
  // Scalar models on [0, 10], steps 1 and 1.5, |w| <= 0.1, |v| <= 0.5. Trajectory a: 8, 9.1,
  // 10 (the upper dynamics bound 8 + 1 + 0.1 at t = 0, the domain's upper face at t = 2);
  // trajectory b: 7.2, 8.6, 10 (the lower bound x + 1.5 - 0.1 at t = 0 and 1; the domain's
  // upper face at t = 2). Outputs: d = 0.8, 0.5, 0 within [-1, 1]: no noise row tight.
  const InclusionModel a = scalarModel("a", {1.0}, 0.1, 0.5, 0.0, 10.0, 1);
  const InclusionModel b = scalarModel("b", {1.5}, 0.1, 0.5, 0.0, 10.0, 1);
  Matrix xa(3, 1), xb(3, 1);
  xa << 8.0, 9.1, 10.0;
  xb << 7.2, 8.6, 10.0;
  const WitnessAnalysis w = analyzeWitness(a, b, xa, xb);
  REQUIRE(w.found);
  CHECK(w.horizon == 3);
  CHECK(w.count[static_cast<int>(Family::Domain)] == 2);
  // The steps are exact up to W (h_lo = h_up): process noise, not dynamics. a: t = 0 upper,
  // t = 1 lower (9.1 + 1 - 0.1 = 10); b: t = 0 and t = 1 lower.
  CHECK(w.count[static_cast<int>(Family::ProcessNoise)] == 4);
  CHECK(w.count[static_cast<int>(Family::Dynamics)] == 0);
  CHECK(w.count[static_cast<int>(Family::MeasurementNoise)] == 0);
  CHECK(w.set_by == "domain");
  CHECK(w.region[0] == std::vector<int>{0, 0, 0});

  // A banded step (a cart with an acceleration band): the velocity rows are dynamics.
  const InclusionModel c = cartModel("c", {0.0}, {1.0}, 0.5, 100.0, -5.0, 5.0, 0.0, 0.1, false);
  Matrix xc(2, 2);
  xc << 10.0, 1.0, 10.5, 1.5;  // v+ = v + 0.5 * 1: the upper acceleration bound
  const WitnessAnalysis wc = analyzeWitness(c, c, xc, xc);
  CHECK(wc.count[static_cast<int>(Family::Dynamics)] == 2);  // both copies, v up
  CHECK(wc.count[static_cast<int>(Family::ProcessNoise)] == 4);  // p+ = p + dt v exactly: both sides, both copies
  CHECK(wc.set_by == "dynamics");
}

TEST_CASE("witness analysis: the witness of T - 1 is a common behaviour of both models", "[detect][witness]") {
  struct Pair {
    InclusionModel a, b;
  };
  const Pair pairs[] = {
      {scalarModel("slow", {1.0}, 0.1, 0.5, -10.0, 200.0, 1), scalarModel("fast", {2.0}, 0.1, 0.5, -10.0, 200.0, 1)},
      {scalarModel("a", {1.0, 1.4, 1.2}, 0.05, 0.3, 0.0, 40.0, 3), scalarModel("b", {1.2}, 0.05, 0.3, 0.0, 40.0, 2)},
      {cartModel("slow", {-0.2}, {0.2}, 0.5, 60.0, 0.0, 4.0, 0.01, 0.2, false),
       cartModel("fast", {0.5}, {0.9}, 0.5, 60.0, 0.0, 4.0, 0.01, 0.2, false)}};
  for (const Pair& p : pairs) {
    DetectOptions o;
    o.t_max = 128;
    o.threads = 1;
    const PairResult r = detectionTime(p.a, p.b, o);
    REQUIRE(r.detected);
    REQUIRE(r.T > 1);
    const WitnessAnalysis w = explainDetection(p.a, p.b, r.T, o.horizon);
    INFO(p.a.name << "/" << p.b.name << " T = " << r.T);
    REQUIRE(w.found);
    CHECK(w.horizon == r.T - 1);
    CHECK(w.x[0].rows() == r.T - 1);
    CHECK(isCommonBehaviour(p.a, w.x[0], p.b, w.x[1], 1e-6));
    for (int m = 0; m < 2; ++m)
      for (int region : w.region[m]) CHECK(region >= 0);
    CHECK(!w.set_by.empty());
    // The CSV holds one row per step and model, after the header.
    const std::string csv = witnessCsv(w, p.a, p.b);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 2 * w.horizon);
  }
}
