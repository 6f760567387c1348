// Theorem 2 and Algorithm 4 online: hand-derived invalidation times, soundness on simulated
// trajectories (noise at the box edges, several regions), invalidation of the other model
// within the pair's detection time, and brute-force enumeration as an independent check.
#include <catch2/catch.hpp>

#include <random>

#include "core/error.hpp"
#include "test_models.hpp"

using namespace discern;
using namespace discern::discrimination;
using discern::test::cartModel;
using discern::test::column;
using discern::test::scalarModel;


TEST_CASE("invalidation time derived by hand", "[invalidate]") {
  // x+ = x + 1 (no noise), |v| <= 0.4, data y_t = 2t: x_0 in [t - 0.4, t + 0.4] for every t,
  // empty as soon as t = 1 is seen. x+ = x + 2 explains the data exactly.
  const InclusionModel slow = scalarModel("slow", {1.0}, 0.0, 0.4, -10.0, 100.0, 3);
  const InclusionModel fast = scalarModel("fast", {2.0}, 0.0, 0.4, -10.0, 100.0, 2);
  const Matrix y = column({0, 2, 4, 6, 8, 10});
  for (Formulation f : {Formulation::Sos1, Formulation::BigM, Formulation::Hull, Formulation::Auto})
    for (Window w : {Window::Sliding, Window::AllData}) {
      OnlineOptions o;
      o.horizon.formulation = f;
      o.window = w;
      o.T = 2;
      o.threads = 1;
      const OnlineResult r = runOnline({slow, fast}, y, o);
      CHECK(r.t_max[0] == 1);
      CHECK(r.t_max[1] == -1);
      CHECK(r.flags[0][0] == 1);
      for (int t = 1; t < 6; ++t) CHECK(r.flags[0][t] == 0);
      for (int t = 0; t < 6; ++t) CHECK(r.flags[1][t] == 1);
    }
  // Algorithm 4 on one window keeps only the fast model.
  CHECK(findModels({slow, fast}, y, HorizonOptions{}) == std::vector<int>{1});
}

TEST_CASE("a window of length 1 cannot invalidate what a longer one does", "[invalidate]") {
  // Sliding window T = 1: every single output is explained by some state, so nothing is ever
  // invalidated; the same data with T = 3 invalidates the slow model.
  const InclusionModel slow = scalarModel("slow", {1.0}, 0.0, 0.4, -10.0, 100.0, 1);
  const Matrix y = column({0, 2, 4, 6});
  OnlineOptions o;
  o.T = 1;
  CHECK(runOnline({slow}, y, o).t_max[0] == -1);
  o.T = 3;
  CHECK(runOnline({slow}, y, o).t_max[0] == 1);
}

TEST_CASE("simulated trajectories of a model never invalidate it", "[invalidate][soundness]") {
  // Several regions with different accelerations, noise at the box edges half of the time.
  const InclusionModel a = cartModel("a", {-0.5, 0.5, -1.0}, {0.5, 1.5, 0.0}, 0.1, 30.0, 1.0,
                                     12.0, 0.02, 0.05, false);
  const InclusionModel b = cartModel("b", {1.0, 2.0}, {2.0, 3.0}, 0.1, 30.0, 1.0, 12.0, 0.02, 0.05,
                                     true);
  std::mt19937 rng(12345);
  int checked = 0;
  for (const InclusionModel* m : {&a, &b})
    for (int run = 0; run < 12; ++run) {
      Vector x0(2);
      x0 << 0.5 + run, 2.0 + 0.3 * run;
      const test::Trajectory tr = test::simulate(*m, x0, 40, rng);
      REQUIRE(tr.y.rows() >= 5);
      for (Window w : {Window::Sliding, Window::AllData}) {
        OnlineOptions o;
        o.window = w;
        o.T = 6;
        o.threads = 1;
        o.horizon.formulation = run % 3 == 0 ? Formulation::Sos1
                                : run % 3 == 1 ? Formulation::BigM : Formulation::Hull;
        const OnlineResult r = runOnline({*m}, tr.y, o);
        INFO("model " << m->name << " run " << run);
        CHECK(r.t_max[0] == -1);
        ++checked;
      }
    }
  CHECK(checked == 48);
}

TEST_CASE("the other model is invalidated within the detection time", "[invalidate]") {
  // If the pair is T*-distinguishable, no window of T* outputs of model b is explained by model
  // a: with a sliding window of length T*, a is invalidated by step T* - 1 at the latest.
  const InclusionModel a = scalarModel("a", {1.0, 1.2}, 0.1, 0.5, 0.0, 60.0, 2);
  const InclusionModel b = scalarModel("b", {2.0, 2.4}, 0.1, 0.5, 0.0, 60.0, 2);
  DetectOptions d;
  d.threads = 1;
  const PairResult p = detectionTime(a, b, d);
  REQUIRE(p.detected);
  std::mt19937 rng(7);
  for (int run = 0; run < 10; ++run) {
    Vector x0 = Vector::Constant(1, 0.5 + run);
    const test::Trajectory tr = test::simulate(b, x0, p.T + 3, rng);
    REQUIRE(tr.y.rows() >= p.T);
    OnlineOptions o;
    o.T = p.T;
    o.threads = 1;
    const OnlineResult r = runOnline({a, b}, tr.y, o);
    CHECK(r.t_max[0] >= 0);
    CHECK(r.t_max[0] <= p.T - 1);
    CHECK(r.t_max[1] == -1);
  }
}

TEST_CASE("invalidation agrees with brute-force enumeration", "[invalidate]") {
  const InclusionModel m = scalarModel("m", {1.0, 2.5}, 0.1, 0.3, 0.0, 20.0, 2);
  std::mt19937 rng(99);
  // Steps of the model (1 in [0, 10], 2.5 in [10, 20]) disturbed by up to +-0.9: the window is
  // sometimes explained (|w| <= 0.1 and |v| <= 0.3 absorb small disturbances), sometimes not.
  std::uniform_real_distribution<double> disturb(-0.9, 0.9);
  int consistent = 0, invalid = 0;
  for (int run = 0; run < 30; ++run) {
    std::vector<double> y{2.0 + run * 0.5};
    for (int t = 1; t < 6; ++t)
      y.push_back(y.back() + (y.back() < 10.0 ? 1.0 : 2.5) + disturb(rng) * (run % 3) / 2.0);
    const Matrix Y = column(y);
    const bool brute = test::bruteForceConsistent(m, Y);
    for (Formulation f : {Formulation::Sos1, Formulation::BigM, Formulation::Hull, Formulation::Auto}) {
      HorizonOptions h;
      h.formulation = f;
      const SolveRecord r = checkConsistent(m, Y, h);
      CHECK(r.answer == (brute ? Feasibility::Feasible : Feasibility::Infeasible));
    }
    (brute ? consistent : invalid)++;
  }
  CHECK(consistent > 0);  // both answers occur in the sample
  CHECK(invalid > 0);
}

TEST_CASE("bound tightening keeps every simulated trajectory inside its boxes", "[tightening]") {
  const InclusionModel m = cartModel("m", {-0.5, 0.5, -1.0, 0.2}, {0.5, 1.5, 0.0, 0.9}, 0.1, 40.0,
                                     0.5, 15.0, 0.05, 0.1, true);
  std::mt19937 rng(2024);
  for (int run = 0; run < 20; ++run) {
    Vector x0(2);
    x0 << 0.2 + run, 1.0 + 0.4 * run;
    const test::Trajectory tr = test::simulate(m, x0, 30, rng);
    const int T = static_cast<int>(tr.y.rows());
    REQUIRE(T >= 3);
    const OutputWindow window{tr.y};
    const HorizonBoxes boxes = tightenSingle(m, T, &window, TighteningOptions{});
    REQUIRE_FALSE(boxes.empty);
    for (int t = 0; t < T; ++t) {
      INFO("run " << run << " t " << t);
      CHECK(boxes.x[t].contains(tr.x[t], 1e-9));
      CHECK(boxes.region_possible[t][test::regionOf(m, tr.x[t])]);
    }
    // Without outputs (behaviour boxes): the same.
    const HorizonBoxes free = tightenSingle(m, T, nullptr, TighteningOptions{});
    for (int t = 0; t < T; ++t) CHECK(free.x[t].contains(tr.x[t], 1e-9));
  }
}

TEST_CASE("bound tightening narrows the boxes and fixes region binaries", "[tightening]") {
  // p moves forward at v in [1, 12] with 4 regions along p in [0, 40]: at T = 30 steps of 0.1 s,
  // the first state must satisfy p_0 + 29 * 0.1 * 1 <= 40 ... and at t the reachable p lies in
  // few regions; the boxes shrink below the domain and some regions are ruled out.
  const InclusionModel m = cartModel("m", {0, 0, 0, 0}, {0.1, 0.1, 0.1, 0.1}, 0.1, 40.0, 1.0, 12.0,
                                     0.0, 0.1, false);
  const int T = 30;
  const HorizonBoxes b = tightenSingle(m, T, nullptr, TighteningOptions{});
  REQUIRE_FALSE(b.empty);
  // p_{T-1} >= p_0 + (T-1) dt v_min = 2.9 > 0 = domain lower bound.
  CHECK(b.x[T - 1].lo[0] >= 2.9 - 1e-5);
  CHECK(b.x[0].hi[0] <= 40.0 - 2.9 + 1e-5);
  // The domain transit time: v in [1, 12], v never decreases, p crosses 40 in <= 401 steps.
  int ruled_out = 0;
  for (int t = 0; t < T; ++t)
    for (char c : b.region_possible[t]) ruled_out += !c;
  CHECK(ruled_out == 0);  // all four regions are reachable at every t for this short horizon
  // With outputs pinning p_t = 5 + t: only the regions holding 5 + t remain.
  Matrix y(T, 1);
  for (int t = 0; t < T; ++t) y(t, 0) = 5.0 + 1.0 * t * 0.1 * 10.0;
  const OutputWindow w{y};
  const HorizonBoxes pinned = tightenSingle(m, T, &w, TighteningOptions{});
  REQUIRE_FALSE(pinned.empty);
  for (int t = 0; t < T; ++t) {
    int possible = 0;
    for (char c : pinned.region_possible[t]) possible += c;
    CHECK(possible <= 2);
    CHECK(pinned.x[t].hi[0] - pinned.x[t].lo[0] <= 0.2 + 1e-6);  // outward rounding margins
  }
}

TEST_CASE("online input errors", "[invalidate]") {
  const InclusionModel m = scalarModel("m", {1.0}, 0.0, 0.4, 0.0, 10.0, 1);
  Matrix y(3, 2);
  y.setZero();
  CHECK_THROWS_AS(runOnline({m}, y, OnlineOptions{}), core::InputError);
  OnlineOptions o;
  o.T = 0;
  CHECK_THROWS_AS(runOnline({m}, column({1, 2}), o), core::InputError);
}
