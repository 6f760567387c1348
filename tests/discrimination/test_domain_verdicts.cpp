// Verdicts for data that leave a model's domain (domain_check.hpp, invalidation.hpp): the domain
// status of a step against a hand rule (the union of the regions is a box here), the soundness
// of Theorem 2 for simulated trajectories of the model inside its domain with noise at V and at
// V / 2, the two reasons of an invalidation, the first invalidating step against Algorithm 4
// online, and the domain transit time beside T (a T above it is vacuous).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <random>
#include <unistd.h>

#include "core/mps.hpp"
#include "milp/solver.hpp"
#include "test_models.hpp"

using namespace discern;
using namespace discern::discrimination;
using discern::test::cartModel;
using discern::test::column;
using discern::test::scalarModel;

namespace {


/// The cart's domain is the box [0, length] x [v_lo, v_hi] (its regions tile p): by hand, a
/// measured (p, v) with noise box [-e_p, e_p] x [-e_v, e_v] is inside iff the whole noise box
/// is, outside iff it misses the box.
DomainStatus handStatus(double p, double v, double e_p, double e_v, double length, double v_lo, double v_hi) {
  const bool inside = p - e_p >= 0 && p + e_p <= length && v - e_v >= v_lo && v + e_v <= v_hi;
  const bool misses = p + e_p < 0 || p - e_p > length || v + e_v < v_lo || v - e_v > v_hi;
  return inside ? DomainStatus::Inside : misses ? DomainStatus::Outside : DomainStatus::Edge;
}

/// A copy of m whose V is scaled by `factor` (the model used to draw the noise).
InclusionModel withNoise(InclusionModel m, double factor) {
  m.V.lo *= factor;
  m.V.hi *= factor;
  return m;
}

}  // namespace

TEST_CASE("domain status of a step agrees with the hand rule, across region faces", "[domain]") {
  // Three regions along p, so many noise boxes straddle a face (the covering test must split).
  const InclusionModel m = cartModel("cart", {-0.5, 0.5, -1.0}, {0.5, 1.5, 0.0}, 0.1, 30.0, 1.0, 12.0, 0.02, 0.5, true);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> p(-2.0, 32.0), v(0.0, 13.0);
  int counts[3] = {0, 0, 0};
  for (int k = 0; k < 400; ++k) {
    Matrix y(1, 2);
    y << p(rng), v(rng);
    if (k < 8) y(0, 0) = 10.0 * (k % 4) + (k < 4 ? 0.0 : 0.3);  // on and near the faces 0, 10, 20, 30
    const DomainStatus s = domainStatus(m, y, HorizonOptions{}, DomainCheckOptions{})[0];
    const DomainStatus h = handStatus(y(0, 0), y(0, 1), 0.5, 0.5, 30.0, 1.0, 12.0);
    INFO("y = (" << y(0, 0) << ", " << y(0, 1) << ")");
    CHECK(s == h);
    ++counts[static_cast<int>(h)];
  }
  CHECK(counts[0] > 50);
  CHECK(counts[1] > 20);
  CHECK(counts[2] > 20);
}

TEST_CASE("an unobserved state leaves no step inside the domain", "[domain]") {
  // Output p only: v is not measured, X(y) is unbounded in v, so no step can be Inside; a p far
  // from [0, 30] is still Outside.
  const InclusionModel m = cartModel("cart", {0.0}, {1.0}, 0.1, 30.0, 1.0, 12.0, 0.02, 0.5, false);
  const std::vector<DomainStatus> s = domainStatus(m, column({15.0, 40.0}), HorizonOptions{}, DomainCheckOptions{});
  CHECK(s[0] == DomainStatus::Edge);
  CHECK(s[1] == DomainStatus::Outside);
  CHECK_FALSE(consistentBox(m, Vector::Constant(1, 15.0), DomainCheckOptions{}).has_value());
}

TEST_CASE("true-model trajectories inside the domain are never invalidated, noise at V and V/2", "[domain][soundness]") {
  // States inside the domain, successors inside the model's bounds (the ends of A x + h and of
  // W), measurement noise at the corners of the noise box: Theorem 2 must keep the model on
  // every step that lies inside its domain.
  const InclusionModel m = cartModel("cart", {-0.5, 0.5, -1.0}, {0.5, 1.5, 0.0}, 0.1, 30.0, 1.0, 12.0, 0.02, 0.05, true);
  std::mt19937 rng(2024);
  int judged = 0, all_inside = 0;
  for (double factor : {1.0, 0.5}) {
    const InclusionModel noisy = withNoise(m, factor);
    for (int run = 0; run < 16; ++run) {
      Vector x0(2);
      x0 << 1.0 + 1.5 * run, 2.0 + 0.5 * (run % 8);
      const test::Trajectory tr = test::simulate(noisy, x0, 30, rng, /*edge=*/1.0);
      REQUIRE(tr.y.rows() >= 3);
      // The steps up to the first one not inside the domain (the true model's guarantee).
      std::vector<DomainStatus> s = domainStatus(m, tr.y, HorizonOptions{}, DomainCheckOptions{});
      long inside = 0;
      while (inside < tr.y.rows() && s[static_cast<std::size_t>(inside)] == DomainStatus::Inside) ++inside;
      if (inside == 0) continue;
      const Matrix y = tr.y.topRows(inside);
      HorizonOptions h;
      h.formulation = run % 2 ? Formulation::Sos1 : Formulation::Hull;
      const Judgement j = judgeModel(m, y, h, DomainCheckOptions{});
      INFO("noise factor " << factor << ", run " << run << ", " << inside << " steps");
      CHECK(j.verdict == Verdict::Consistent);
      CHECK(j.inside == inside);
      // Algorithm 4 online with a sliding window keeps it at every step too.
      OnlineOptions o;
      o.horizon = h;
      o.T = 5;
      o.threads = 1;
      CHECK(runOnline({m}, y, o).t_max[0] == -1);
      ++judged;
      all_inside += inside == tr.y.rows() ? 1 : 0;
    }
  }
  CHECK(judged >= 28);
  CHECK(all_inside >= 8);
}

TEST_CASE("an invalidation says whether the data left the domain or contradict the dynamics", "[domain][invalidate]") {
  // slow: x+ = x + 1 on [0, 20]; |w| <= 0.1, |v| <= 0.5.
  const InclusionModel slow = scalarModel("slow", {1.0}, 0.1, 0.5, 0.0, 20.0, 2);
  // y_t = 2t inside [0.5, 19.5]: the slope contradicts x+ = x + 1 with |w| <= 0.1.
  const Judgement fast = judgeModel(slow, column({1, 3, 5, 7, 9}), HorizonOptions{}, DomainCheckOptions{});
  CHECK(fast.verdict == Verdict::InconsistentDynamics);
  CHECK(fast.inside == 5);
  // y_t = 17 + t with the slow dynamics, leaving [0, 20] at t = 4 (y = 21: no consistent state).
  const Judgement leaving = judgeModel(slow, column({17, 18, 19, 20, 21, 22}), HorizonOptions{}, DomainCheckOptions{});
  CHECK(leaving.verdict == Verdict::OutsideDomain);
  CHECK(leaving.inside == 3);   // 17, 18, 19: noise box [y - 0.5, y + 0.5] inside [0, 20]
  CHECK(leaving.edge == 1);     // 20: [19.5, 20.5] meets the domain
  CHECK(leaving.outside == 2);  // 21, 22
  CHECK(shortName(leaving.verdict) == std::string("domain"));
  // Online with all data: the verdict of the first invalidation is kept.
  OnlineOptions o;
  o.window = Window::AllData;
  o.threads = 1;
  const OnlineResult r = runOnline({slow}, column({17, 18, 19, 20, 21, 22}), o);
  REQUIRE(r.t_max[0] >= 0);
  CHECK(r.reason[0] == Verdict::OutsideDomain);
  CHECK(r.domain[0][4] == DomainStatus::Outside);
  const OnlineResult d = runOnline({slow}, column({1, 3, 5, 7, 9}), o);
  CHECK(d.t_max[0] == 2);  // x_2 <= x_0 + 2.2 with x_0 <= 1.5 misses [4.5, 5.5]
  CHECK(d.reason[0] == Verdict::InconsistentDynamics);
}

TEST_CASE("the first invalidating step is Algorithm 4's t_max with all data", "[invalidate]") {
  const InclusionModel a = scalarModel("a", {1.0, 1.3}, 0.05, 0.3, 0.0, 40.0, 2);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> step(0.6, 1.8);
  for (int run = 0; run < 8; ++run) {
    std::vector<double> y{2.0};
    for (int t = 1; t < 14; ++t) y.push_back(y.back() + step(rng));
    OnlineOptions o;
    o.window = Window::AllData;
    o.threads = 1;
    const OnlineResult r = runOnline({a}, column(y), o);
    CHECK(firstInvalidatingStep(a, column(y), HorizonOptions{}) == r.t_max[0]);
  }
}

TEST_CASE("detection time of identical models is vacuous; the scalar example is not", "[detect][transit]") {
  DetectOptions d;
  d.threads = 1;
  // x+ = x + 1 on [0, 100], |w| <= 0.1, |v| <= 0.5, twice: the longest behaviour has
  // (T - 1) 0.9 <= 100, T = 112; every T <= 112 has a common behaviour (the same one), so the
  // detection time is 113 = transit + 1: the domain alone separates them.
  const InclusionModel a = scalarModel("a", {1.0}, 0.1, 0.5, 0.0, 100.0, 2);
  const InclusionModel b = scalarModel("b", {1.0}, 0.1, 0.5, 0.0, 100.0, 1);
  const PairResult same = detectionTime(a, b, d);
  const TransitResult ts = pairTransitTime(a, b, d);
  REQUIRE(same.detected);
  CHECK(ts.T == 112);
  CHECK(ts.exact);
  CHECK(same.T == 113);
  CHECK(vacuousDetection(same, ts));
  // docs/inclusion-model-json.md: slow x + 1 (two regions), fast x + 2 on [0, 100]: T = 4 by
  // (T - 1)(1 - 0.2) <= 2; fast's longest behaviour (T - 1) 1.9 <= 100, T = 53.
  const InclusionModel slow = scalarModel("slow", {1.0}, 0.1, 0.5, 0.0, 100.0, 2);
  const InclusionModel fast = scalarModel("fast", {2.0}, 0.1, 0.5, 0.0, 100.0, 1);
  const PairResult sf = detectionTime(slow, fast, d);
  const TransitResult tf = pairTransitTime(slow, fast, d);
  CHECK(sf.T == 4);
  CHECK(tf.T == 53);
  CHECK_FALSE(vacuousDetection(sf, tf));
}

TEST_CASE("a horizon decided by propagation is exported as its MILP before propagation", "[detect][mps]") {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("discern_verdicts_mps_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  const InclusionModel a = scalarModel("a", {1.0}, 0.1, 0.5, 0.0, 30.0, 2);
  const InclusionModel b = scalarModel("b", {2.0}, 0.1, 0.5, 0.0, 30.0, 3);
  HorizonOptions h;
  h.formulation = Formulation::BigM;
  h.export_mps_dir = dir;
  // T = 40 > both transit times: propagation proves it empty.
  const SolveRecord r = checkDistinguishable(a, b, 40, h);
  REQUIRE(r.by_propagation);
  CHECK(r.mps_file == (std::filesystem::path(dir) / "detect_a_b_N2-3_T40_bigm.mps").string());
  const core::Model back = core::readMps(r.mps_file);
  CHECK(back.numColumns() > 80);  // every state column of both copies, every region's binary
  milp::Options mo;
  mo.feasibility_mode = true;
  CHECK(milp::solve(back, mo).status == core::Status::Infeasible);
  // exportDetectionMilp names the tag, and the feasible T = 3 solves to a checked point.
  h.export_tag = "N7";
  const SolveRecord e = exportDetectionMilp(a, b, 3, h);
  CHECK(std::filesystem::path(e.mps_file).filename() == "detect_a_b_N7_T3_bigm.mps");
  const milp::Result f = milp::solve(core::readMps(e.mps_file), mo);
  CHECK(f.has_solution);
  std::filesystem::remove_all(dir);
}
