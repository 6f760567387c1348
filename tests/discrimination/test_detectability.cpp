// Theorem 1 (T-detectability), the T search and the domain transit time on models whose answers
// are derived by hand, cross-checked between formulations, searches, propagation on/off and a
// brute-force enumeration of mode sequences.
#include <string>
#include <unistd.h>  // getpid: per-process temporary names (parallel test runs)
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/mps.hpp"
#include "milp/solver.hpp"
#include "test_models.hpp"

using namespace discern;
using namespace discern::discrimination;
using discern::test::scalarModel;

namespace {

// Scalar pair x+ = x + h_a + w_a, x+ = x + h_b + w_b (|w| <= w), y = x + v (|v| <= v): the
// difference d_t = x^a_t - x^b_t needs |d_t| <= 2v, and d moves by -(h_b - h_a) + [-2w, 2w] per
// step, so a common behaviour of length T exists iff (T - 1)(h_b - h_a - 2w) <= 4v:
//   smallest distinguishing T = floor(4v / (dh - 2w)) + 2.
int handDetectionTime(double dh, double w, double v) {
  return static_cast<int>(std::floor(4.0 * v / (dh - 2.0 * w))) + 2;
}

DetectOptions options(Formulation f, Search s, bool tighten = true) {
  DetectOptions o;
  o.horizon.formulation = f;
  o.horizon.tightening.enabled = tighten;
  o.search = s;
  o.t_max = 64;
  o.threads = 1;
  return o;
}

}  // namespace

TEST_CASE("scalar pair: detection time equals the hand-derived value", "[detect]") {
  struct Case { double dh, w, v; };
  for (const Case c : {Case{1.0, 0.1, 0.5}, Case{1.0, 0.2, 0.5}, Case{2.0, 0.3, 1.3},
                       Case{0.5, 0.0, 0.9}}) {
    const InclusionModel a = scalarModel("a", {1.0}, c.w, c.v, -10.0, 200.0, 1);
    const InclusionModel b = scalarModel("b", {1.0 + c.dh}, c.w, c.v, -10.0, 200.0, 1);
    const int expected = handDetectionTime(c.dh, c.w, c.v);
    for (Formulation f : {Formulation::Sos1, Formulation::BigM, Formulation::Hull, Formulation::Auto})
      for (Search s : {Search::Bisect, Search::Linear})
        for (bool tighten : {true, false}) {
          INFO("dh=" << c.dh << " w=" << c.w << " v=" << c.v << " " << toString(f) << " "
                     << toString(s) << " tighten=" << tighten);
          const PairResult r = detectionTime(a, b, options(f, s, tighten));
          REQUIRE(r.detected);
          CHECK(r.T == expected);
          CHECK(r.minimal);
        }
  }
}

TEST_CASE("scalar pair: noise that can cancel the drift is never distinguishable", "[detect]") {
  // dh <= 2w: the difference can be held at 0 for ever (until the domain ends, at the same time
  // for both, so the search hits t_max without a proof).
  const InclusionModel a = scalarModel("a", {1.0}, 0.3, 0.1, 0.0, 1000.0, 1);
  const InclusionModel b = scalarModel("b", {1.5}, 0.3, 0.1, 0.0, 1000.0, 1);
  DetectOptions o = options(Formulation::BigM, Search::Bisect);
  o.t_max = 40;
  const PairResult r = detectionTime(a, b, o);
  CHECK_FALSE(r.detected);
  for (const SolveRecord& rec : r.tries) CHECK(rec.answer == Feasibility::Feasible);
}

TEST_CASE("split regions with the same dynamics give the same detection time", "[detect]") {
  // The same systems as above, but the domain cut into 4 and 3 regions: binaries appear, the
  // behaviours do not change.
  const InclusionModel a = scalarModel("a", {1.0}, 0.1, 0.5, -10.0, 40.0, 4);
  const InclusionModel b = scalarModel("b", {2.0}, 0.1, 0.5, -10.0, 40.0, 3);
  const int expected = handDetectionTime(1.0, 0.1, 0.5);
  for (Formulation f : {Formulation::Sos1, Formulation::BigM, Formulation::Hull, Formulation::Auto})
    for (bool tighten : {true, false}) {
      const PairResult r = detectionTime(a, b, options(f, Search::Bisect, tighten));
      REQUIRE(r.detected);
      CHECK(r.T == expected);
    }
}

TEST_CASE("switching scalar pairs agree with brute-force enumeration", "[detect]") {
  // Model a switches its step at x = 5; model b has its own split. Enumeration of all mode
  // sequences (one LP each) decides Theorem 1 independently for every T.
  const InclusionModel a = scalarModel("a", {1.0, 3.0}, 0.05, 0.4, 0.0, 10.0, 2);
  const InclusionModel b = scalarModel("b", {2.0, 1.5}, 0.05, 0.4, 0.0, 10.0, 2);
  int brute = 0;
  for (int T = 1; T <= 6; ++T) {
    const bool common = test::bruteForceCommonBehaviour(a, b, T);
    for (Formulation f : {Formulation::Sos1, Formulation::BigM, Formulation::Hull, Formulation::Auto})
      for (bool tighten : {true, false}) {
        HorizonOptions h;
        h.formulation = f;
        h.tightening.enabled = tighten;
        INFO("T=" << T << " " << toString(f) << " tighten=" << tighten);
        const SolveRecord r = checkDistinguishable(a, b, T, h);
        CHECK(r.answer == (common ? Feasibility::Feasible : Feasibility::Infeasible));
      }
    if (!common && brute == 0) brute = T;
  }
  REQUIRE(brute > 0);  // the pair separates within 6 steps
  for (Search s : {Search::Bisect, Search::Linear}) {
    const PairResult r = detectionTime(a, b, options(Formulation::Sos1, s));
    CHECK(r.T == brute);
  }
}

TEST_CASE("2-D decoupled pair: T is the smaller of the two scalar times", "[detect]") {
  // x = (x1, x2), each coordinate its own scalar pair; y = x + v. The pair is distinguished as
  // soon as either coordinate is.
  auto model = [](const std::string& name, double h1, double h2) {
    InclusionModel m;
    m.name = name;
    m.state_names = {"x1", "x2"};
    m.output_names = {"y1", "y2"};
    m.C = Matrix::Identity(2, 2);
    m.W = Box::uniform(2, -0.1, 0.1);
    m.V = Box::uniform(2, -0.5, 0.5);
    for (int i = 0; i < 2; ++i) {  // two regions along x1
      StateRegion r;
      r.S = Matrix(4, 2);
      r.S << 1, 0, -1, 0, 0, 1, 0, -1;
      r.beta = Vector(4);
      r.beta << 100.0 * (i + 1), -100.0 * i, 300.0, 10.0;
      r.A_lo = r.A_up = Matrix::Identity(2, 2);
      r.h_lo = r.h_up = Vector(2);
      r.h_lo << h1, h2;
      r.h_up = r.h_lo;
      m.regions.push_back(r);
    }
    m.finalize();
    return m;
  };
  const InclusionModel a = model("a", 1.0, 1.0);
  const InclusionModel b = model("b", 1.5, 2.0);
  const int expected = std::min(handDetectionTime(0.5, 0.1, 0.5), handDetectionTime(1.0, 0.1, 0.5));
  for (Formulation f : {Formulation::Sos1, Formulation::BigM, Formulation::Hull, Formulation::Auto}) {
    const PairResult r = detectionTime(a, b, options(f, Search::Bisect));
    REQUIRE(r.detected);
    CHECK(r.T == expected);
  }
}

TEST_CASE("domain transit time of a scalar model", "[transit]") {
  // x+ = x + 1 + w, w in [-0.2, 0.3], x in [0, 10]: the slowest behaviour moves 0.8 a step, so a
  // behaviour of length T exists iff 0.8 (T - 1) <= 10: T <= 13.
  InclusionModel m = scalarModel("m", {1.0}, 0.0, 0.1, 0.0, 10.0, 3);
  m.W = Box{Vector::Constant(1, -0.2), Vector::Constant(1, 0.3)};
  m.finalize();
  for (Formulation f : {Formulation::Sos1, Formulation::BigM, Formulation::Hull, Formulation::Auto})
    for (Search s : {Search::Bisect, Search::Linear}) {
      const TransitResult r = domainTransitTime(m, options(f, s));
      REQUIRE(r.bounded);
      CHECK(r.T == 13);
      CHECK(r.exact);
    }
  // A pair: the shorter of the two (x + 2 covers the domain in 1 + floor(10 / 1.8) = 6 steps).
  InclusionModel fast = scalarModel("fast", {2.0}, 0.0, 0.1, 0.0, 10.0, 1);
  fast.W = m.W;
  fast.finalize();
  const TransitResult p = pairTransitTime(m, fast, options(Formulation::BigM, Search::Bisect));
  CHECK(p.T == 6);
}

TEST_CASE("all pairs in parallel give the pairwise answers", "[detect]") {
  std::vector<InclusionModel> models = {
      scalarModel("m1", {1.0}, 0.1, 0.5, -10.0, 200.0, 2),
      scalarModel("m2", {2.0}, 0.1, 0.5, -10.0, 200.0, 3),
      scalarModel("m3", {3.5}, 0.1, 0.5, -10.0, 200.0, 1)};
  DetectOptions o = options(Formulation::BigM, Search::Bisect);
  o.threads = 3;
  const std::vector<PairResult> all = detectAllPairs(models, o);
  REQUIRE(all.size() == 3);
  const double steps[] = {1.0, 2.0, 3.5};
  for (const PairResult& p : all) {
    REQUIRE(p.detected);
    CHECK(p.T == handDetectionTime(steps[p.b] - steps[p.a], 0.1, 0.5));
  }
}

TEST_CASE("exported MPS files give the same answers when read back", "[detect][mps]") {
  const std::string dir = (std::filesystem::temp_directory_path() / ("discern_h1_detect_mps_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  const InclusionModel a = scalarModel("a", {1.0, 3.0}, 0.05, 0.4, 0.0, 10.0, 2);
  const InclusionModel b = scalarModel("b", {2.0, 1.5, 2.5}, 0.05, 0.4, 0.0, 10.0, 3);
  int files = 0;
  for (Formulation f : {Formulation::Sos1, Formulation::BigM, Formulation::Hull, Formulation::Auto}) {
    DetectOptions o = options(f, Search::Linear, /*tighten=*/false);
    o.horizon.export_mps_dir = dir;
    const PairResult r = detectionTime(a, b, o);
    for (const SolveRecord& rec : r.tries) {
      REQUIRE_FALSE(rec.mps_file.empty());
      const core::Model back = core::readMps(rec.mps_file);
      CHECK(back.numRows() == rec.rows);
      CHECK(back.numColumns() == rec.cols);
      CHECK(static_cast<int>(back.sosSets().size()) == rec.sos_sets);
      milp::Options mo;
      mo.feasibility_mode = true;
      const milp::Result m = milp::solve(back, mo);
      const bool infeasible = m.status == core::Status::Infeasible;
      CHECK(infeasible == (rec.answer == Feasibility::Infeasible));
      ++files;
    }
  }
  CHECK(files >= 4);
  std::filesystem::remove_all(dir);
}

TEST_CASE("propagation removes binaries but keeps the answer", "[detect]") {
  // Regions along x, x moving forward: at horizon T most steps can only be in few regions.
  const InclusionModel a = scalarModel("a", {1.0}, 0.1, 0.5, 0.0, 30.0, 10);
  const InclusionModel b = scalarModel("b", {1.4}, 0.1, 0.5, 0.0, 30.0, 10);
  HorizonOptions with, without;  // hull formulation (default): small trees at every T
  without.tightening.enabled = false;
  const int T = 12;
  SolveRecord rw, ro;
  buildDetectionMilp(a, b, T, with, &rw);
  buildDetectionMilp(a, b, T, without, &ro);
  CHECK(ro.binaries == 2 * 10 * T);
  CHECK(rw.binaries < ro.binaries);
  CHECK(rw.binaries_fixed > 0);
  for (int t : {2, 6, 12, 20})
    CHECK(checkDistinguishable(a, b, t, with).answer ==
          checkDistinguishable(a, b, t, without).answer);
}

TEST_CASE("bad pairs and horizons are rejected", "[detect]") {
  const InclusionModel a = scalarModel("a", {1.0}, 0.1, 0.5, 0.0, 10.0, 1);
  InclusionModel two = test::cartModel("cart", {0.0}, {1.0}, 0.1, 10.0, 0.0, 5.0, 0.0, 0.1, true);
  HorizonOptions h;
  CHECK_THROWS_AS(checkDistinguishable(a, two, 3, h), core::InputError);
  CHECK_THROWS_AS(checkDistinguishable(a, a, 0, h), core::InputError);
  CHECK_THROWS_AS(parseFormulation("indicator"), core::InputError);
  CHECK_THROWS_AS(detectPairs({a}, {{0, 0}}, DetectOptions{}), core::InputError);
}
