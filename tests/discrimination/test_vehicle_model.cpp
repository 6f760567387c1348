// The vehicle model builder (eqs. (18)-(21) with the corrections of docs/paper-reading.md) and the
// inclusion model's validation: matrices checked entry by entry against the formulas, region
// intersections counted, and a simulated vehicle whose accelerations lie inside the abstraction
// bounds is never invalidated.
#include <catch2/catch.hpp>

#include <random>

#include "core/error.hpp"
#include "test_models.hpp"

using namespace discern;
using namespace discern::discrimination;

namespace {

/// A PWA abstraction on boxes (identity scaling): region k = boxes[k], planes[k].
abstraction::PwaAbstraction pwa(const std::vector<abstraction::Box>& boxes,
                                const std::vector<abstraction::AffinePair>& planes) {
  abstraction::PwaAbstraction p;
  p.scaling = abstraction::InputScaling::identity(boxes[0].dim());
  p.bound = boxes[0];
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    abstraction::PwaRegion r;
    r.box = boxes[k];
    abstraction::boxToHalfspaces(r.box, r.S, r.beta);
    r.planes = planes[k];
    p.regions.push_back(r);
    for (int d = 0; d < boxes[k].dim(); ++d) {
      p.bound.lo[d] = std::min(p.bound.lo[d], boxes[k].lo[d]);
      p.bound.hi[d] = std::max(p.bound.hi[d], boxes[k].hi[d]);
    }
  }
  return p;
}

abstraction::AffinePair plane(std::vector<double> e_lo, double f_lo, std::vector<double> e_up, double f_up) {
  abstraction::AffinePair a;
  a.E_lo = std::move(e_lo);
  a.F_lo = f_lo;
  a.E_up = std::move(e_up);
  a.F_up = f_up;
  return a;
}

struct Fixture {
  // a_x(p_x, v_x): two regions along p_x; a_y(p_x, v_y): three regions along p_x;
  // p_y = f^c(p_x): one region. Inputs given in a non-state order for a_y: (v_y, p_x).
  abstraction::PwaAbstraction fx = pwa(
      {{{0, 20}, {50, 30}}, {{50, 20}, {100, 30}}},
      {plane({0.0, -0.01}, -0.2, {0.0, -0.01}, 0.3), plane({0.0, 0.0}, -0.1, {0.0, 0.0}, 0.1)});
  abstraction::PwaAbstraction fy = pwa(
      {{{-2, 0}, {2, 30}}, {{-2, 30}, {2, 60}}, {{-2, 60}, {2, 100}}},
      {plane({-0.1, 0.0}, 0.0, {-0.1, 0.0}, 0.2), plane({0.0, 0.0}, -0.3, {0.0, 0.0}, -0.1),
       plane({0.0, 0.0}, -0.05, {0.0, 0.0}, 0.05)});
  abstraction::PwaAbstraction fc = pwa({{{0}, {100}}}, {plane({0.01}, -1.0, {0.01}, 1.0)});
  VehicleModelSpec spec() const {
    VehicleModelSpec s;
    s.name = "vehicle";
    s.dt = 0.04;
    s.fx = &fx;
    s.fx_inputs = {kPx, kVx};
    s.fy = &fy;
    s.fy_inputs = {kVy, kPx};
    s.fc = &fc;
    s.fc_inputs = {kPx};
    s.W = Box::uniform(4, -1e-4, 1e-4);
    s.V = Box::uniform(4, -0.05, 0.05);
    return s;
  }
};

}  // namespace

TEST_CASE("vehicle model matrices follow (19) and (21) corrected", "[vehicle]") {
  Fixture f;
  const InclusionModel m = buildVehicleModel(f.spec());
  // Intersections along p_x of [0,50],[50,100] with [0,30],[30,60],[60,100]: 4 full-dimensional.
  REQUIRE(m.regions.size() == 4);
  const double dt = 0.04;
  const StateRegion& r = m.regions[0];  // p_x in [0, 30]: fx region 0, fy region 0
  Matrix N = Matrix::Identity(4, 4);
  N(0, 1) = dt;
  N(2, 3) = dt;
  Matrix lo = N, up = N;
  lo(1, 1) += dt * -0.01;  // E^{fx} on v_x
  up(1, 1) += dt * -0.01;
  lo(3, 3) += dt * -0.1;   // E^{fy} on v_y (its first input)
  up(3, 3) += dt * -0.1;
  CHECK((r.A_lo - lo).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((r.A_up - up).cwiseAbs().maxCoeff() < 1e-15);
  CHECK(r.h_lo[0] == 0.0);
  CHECK(r.h_lo[2] == 0.0);
  CHECK(r.h_lo[1] == Approx(-0.2 * dt).margin(1e-12));
  CHECK(r.h_up[1] == Approx(0.3 * dt).margin(1e-12));
  CHECK(r.h_lo[3] == Approx(0.0).margin(1e-12));
  CHECK(r.h_up[3] == Approx(0.2 * dt).margin(1e-12));
  CHECK(r.h_lo[1] <= -0.2 * dt);  // widened outward, never inward
  CHECK(r.h_up[1] >= 0.3 * dt);
  // (21): B = [e_py - E_up T ; E_lo T - e_py], b = [F_up ; -F_lo].
  REQUIRE(m.constraint_regions.size() == 1);
  const ConstraintRegion& c = m.constraint_regions[0];
  CHECK(c.B(0, kPy) == 1.0);
  CHECK(c.B(0, kPx) == Approx(-0.01));
  CHECK(c.B(1, kPy) == -1.0);
  CHECK(c.B(1, kPx) == Approx(0.01));
  CHECK(c.b[0] == Approx(1.0));
  CHECK(c.b[1] == Approx(1.0));
  // Domain: p_x [0, 100], v_x [20, 30], v_y [-2, 2], p_y from (21): |p_y - 0.01 p_x| <= 1.
  CHECK(m.domain.lo[kPx] == Approx(0.0).margin(1e-9));
  CHECK(m.domain.hi[kPx] == Approx(100.0));
  CHECK(m.domain.lo[kPy] == Approx(-1.0).margin(1e-6));
  CHECK(m.domain.hi[kPy] == Approx(2.0).margin(1e-6));
}

TEST_CASE("a simulated vehicle inside the abstraction is never invalidated", "[vehicle][soundness]") {
  Fixture f;
  const InclusionModel m = buildVehicleModel(f.spec());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int run = 0; run < 8; ++run) {
    // True accelerations: a point of [f_lo, f_up] at each state (raw = scaled here); p_y starts
    // inside the f^c band |p_y - 0.01 p_x| <= 1.
    Vector x(4);
    x << 1.0 + run, 22.0 + run, 0.0, 0.1 * (run % 3) - 0.1;
    x[kPy] = 0.01 * x[kPx] + (2 * u(rng) - 1) * 0.9;
    std::vector<Vector> states;
    for (int t = 0; t < 60 && x[kPx] < 100.0; ++t) {
      states.push_back(x);
      double lo, hi;
      const double qx[2] = {x[kPx], x[kVx]}, qy[2] = {x[kVy], x[kPx]};
      REQUIRE(f.fx.evaluateRaw(qx, lo, hi));
      const double ax = lo + (hi - lo) * u(rng);
      REQUIRE(f.fy.evaluateRaw(qy, lo, hi));
      const double ay = lo + (hi - lo) * (run % 2 ? 1.0 : u(rng));  // upper edge on odd runs
      Vector next = x;
      next[kPx] += 0.04 * x[kVx];
      next[kVx] += 0.04 * ax;
      next[kVy] += 0.04 * ay;
      next[kPy] += 0.04 * x[kVy];
      // Stop before the vehicle leaves the f^c band or the v_y range (the model's domain).
      if (std::abs(next[kPy] - 0.01 * next[kPx]) > 0.99 || std::abs(next[kVy]) > 1.99) break;
      x = next;
    }
    REQUIRE(states.size() >= 5);
    Matrix y(static_cast<long>(states.size()), 4);
    for (std::size_t t = 0; t < states.size(); ++t)
      for (int k = 0; k < 4; ++k) y(static_cast<long>(t), k) = states[t][k] + (u(rng) < 0.5 ? 0.05 : -0.05);
    OnlineOptions o;
    o.T = 8;
    o.threads = 1;
    const OnlineResult r = runOnline({m}, y, o);
    INFO("run " << run << " steps " << states.size());
    CHECK(r.t_max[0] == -1);
  }
}

TEST_CASE("vehicle spec errors name the field", "[vehicle]") {
  Fixture f;
  VehicleModelSpec s = f.spec();
  s.fx_inputs = {0};
  CHECK_THROWS_WITH(buildVehicleModel(s), Catch::Contains("fx_inputs"));
  s = f.spec();
  s.fy_inputs = {0, 7};
  CHECK_THROWS_WITH(buildVehicleModel(s), Catch::Contains("fy_inputs"));
  s = f.spec();
  s.dt = 0.0;
  CHECK_THROWS_WITH(buildVehicleModel(s), Catch::Contains("dt"));
  s = f.spec();
  s.fy = nullptr;
  CHECK_THROWS_WITH(buildVehicleModel(s), Catch::Contains("fy"));
  s = f.spec();
  s.V = Box::uniform(3, -1, 1);
  CHECK_THROWS_WITH(buildVehicleModel(s), Catch::Contains("V"));
  // Without f^c, p_y is bounded by nothing: the domain needs state_bounds.
  s = f.spec();
  s.fc = nullptr;
  CHECK_THROWS_WITH(buildVehicleModel(s), Catch::Contains("state_bounds"));
  s.state_bounds = Box{Vector::Constant(4, -1e3), Vector::Constant(4, 1e3)};
  CHECK(buildVehicleModel(s).domain.hi[kPy] == 1e3);
}

TEST_CASE("inclusion model validation names the field", "[model]") {
  InclusionModel m = test::scalarModel("m", {1.0}, 0.1, 0.2, 0.0, 10.0, 2);
  InclusionModel bad = m;
  bad.regions[1].A_lo = Matrix::Identity(2, 2);
  CHECK_THROWS_WITH(bad.finalize(), Catch::Contains("regions[1].A_lo"));
  bad = m;
  bad.regions[0].beta[0] = std::nan("");
  CHECK_THROWS_WITH(bad.finalize(), Catch::Contains("regions[0].beta"));
  bad = m;
  bad.W.lo[0] = 1.0;
  CHECK_THROWS_WITH(bad.finalize(), Catch::Contains("W"));
  bad = m;
  bad.C = Matrix::Identity(2, 1);
  CHECK_THROWS_WITH(bad.finalize(), Catch::Contains("C"));
  bad = m;
  bad.regions.clear();
  CHECK_THROWS_WITH(bad.finalize(), Catch::Contains("regions"));
  // The domain is the regions' bounding box.
  CHECK(m.domain.lo[0] == Approx(0.0).margin(1e-9));
  CHECK(m.domain.hi[0] == Approx(10.0));
}
