// Lemma 1 LP on hand-computed instances; Alg. 2 (incremental) and the one-shot LP cover every
// grid point, and with sigma (Prop. 2) cover dense samples of the box.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "abstraction/affine_abstraction.hpp"
#include "abstraction/incremental_abstraction.hpp"
#include "abstraction/lipschitz_estimate.hpp"

using namespace discern;
using namespace discern::abstraction;

TEST_CASE("Lemma 1: |x| on {-1, 0, 1} needs theta = 1", "[abstraction][lemma1]") {
  LemmaOneProblem pr;
  pr.dim = 1;
  pr.points = {-1.0, 0.0, 1.0};
  pr.f_up = {1.0, 0.0, 1.0};
  pr.f_lo = pr.f_up;
  pr.hull_vertices = {-1.0, 1.0};
  const LemmaOneSolution s = solveLemmaOne(pr);
  REQUIRE(s.status == core::Status::Optimal);
  CHECK(s.theta == Approx(1.0).margin(1e-7));
  for (int i = 0; i < 3; ++i) {
    CHECK(s.planes.upper(&pr.points[i]) >= pr.f_up[i] - 1e-7);
    CHECK(s.planes.lower(&pr.points[i]) <= pr.f_lo[i] + 1e-7);
  }
}

TEST_CASE("Lemma 1: an affine function is matched exactly (theta = 0)", "[abstraction][lemma1]") {
  LemmaOneProblem pr;
  pr.dim = 2;
  for (double x : {0.0, 0.5, 1.0})
    for (double y : {0.0, 1.0}) {
      pr.points.insert(pr.points.end(), {x, y});
      pr.f_up.push_back(2.0 * x - y + 1.0);
    }
  pr.f_lo = pr.f_up;
  pr.hull_vertices = {0, 0, 1, 0, 0, 1, 1, 1};
  const LemmaOneSolution s = solveLemmaOne(pr);
  REQUIRE(s.status == core::Status::Optimal);
  CHECK(s.theta == Approx(0.0).margin(1e-7));
  CHECK(s.planes.E_up[0] == Approx(2.0));
  CHECK(s.planes.E_up[1] == Approx(-1.0));
  CHECK(s.planes.F_up == Approx(1.0));
  CHECK(s.planes.F_lo == Approx(1.0));
}

TEST_CASE("Lemma 1: (17b) keeps the previous planes below / above", "[abstraction][lemma1]") {
  // Previous planes 5 and -5 on V = {0, 1}; a new point x = 2 with f = 0; corners {0, 2}.
  // Gap at 0 is at least 5 - (-5) = 10, reachable with constant planes: theta = 10.
  LemmaOneProblem pr;
  pr.dim = 1;
  pr.points = {2.0};
  pr.f_up = {0.0};
  pr.f_lo = {0.0};
  AffinePair prev;
  prev.E_up = {0.0};
  prev.E_lo = {0.0};
  prev.F_up = 5.0;
  prev.F_lo = -5.0;
  pr.previous = prev;
  pr.previous_vertices = {0.0, 1.0};
  pr.hull_vertices = {0.0, 2.0};
  const LemmaOneSolution s = solveLemmaOne(pr);
  REQUIRE(s.status == core::Status::Optimal);
  CHECK(s.theta == Approx(10.0));
  for (double v : {0.0, 1.0}) {
    CHECK(s.planes.upper(&v) >= 5.0 - 1e-7);
    CHECK(s.planes.lower(&v) <= -5.0 + 1e-7);
  }
}

TEST_CASE("repairPlanes makes the planes valid exactly", "[abstraction][lemma1]") {
  AffinePair p;
  p.E_up = {1.0};
  p.E_lo = {1.0};
  p.F_up = 0.0;
  p.F_lo = 0.0;
  const std::vector<double> pts = {0.1, 0.2, 0.3};
  const std::vector<double> fu = {0.1 + 1e-8, 0.2, 0.3 + 3e-8}, fl = {0.1 - 2e-8, 0.2, 0.3};
  const double shift = repairPlanes(p, pts, fu, fl);
  CHECK(shift == Approx(3e-8).epsilon(1e-3));
  for (int i = 0; i < 3; ++i) {
    CHECK(p.upper(&pts[i]) >= fu[i]);
    CHECK(p.lower(&pts[i]) <= fl[i]);
  }
}

TEST_CASE("Sigma of Prop. 2 and the box-centre bound", "[abstraction][sigma]") {
  CHECK(sigmaBound(SigmaRule::Proposition2, 1, 2.0, 0.1) == Approx(0.1));           // sqrt(1/4)*2*0.1
  CHECK(sigmaBound(SigmaRule::Proposition2, 3, 1.0, 1.0) == Approx(std::sqrt(3.0 / 8.0)));
  CHECK(sigmaBound(SigmaRule::BoxCentre, 3, 1.0, 1.0) == Approx(0.5));
}

namespace {

SampleSet noisyData2d(std::size_t N, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet s(2);
  for (std::size_t j = 0; j < N; ++j) {
    const double x = u(rng), y = u(rng);
    s.add({x, y}, x * std::cos(3.0 * y) + 0.02 * (u(rng) - 0.5), 0.0, 0.01);
  }
  return s;
}

}  // namespace

TEST_CASE("Alg. 2 and the one-shot LP cover the grid, and with sigma dense samples", "[abstraction][alg2]") {
  const SampleSet s = noisyData2d(500, 3);
  for (Norm norm : {Norm::Inf, Norm::One, Norm::Two}) {
    LipschitzOptions lo;
    lo.norm = norm;
    const DataDrivenBounds b(s, norm, estimateLipschitz(s, lo).L);
    Box box;
    box.lo = {0.1, 0.2};
    box.hi = {0.6, 0.9};
    AbstractionOptions opt;
    opt.resolution = 0.1;
    double theta_lp[2] = {0, 0};
    for (AbstractionMode mode : {AbstractionMode::Incremental, AbstractionMode::OneShot}) {
      opt.mode = mode;
      const BoxAbstraction a = abstractBox(b, box, opt);
      INFO("norm=" << toString(norm) << " mode=" << static_cast<int>(mode));
      CHECK(a.grid_points == 6 * 8);
      CHECK(a.sigma > 0.0);
      if (mode == AbstractionMode::Incremental) CHECK(a.lp_solves > 1);
      theta_lp[static_cast<int>(mode)] = a.theta_lp;
      // Every grid point, without the sigma margin.
      const Grid g(box, a.intervals);
      std::vector<double> q(2);
      for (std::size_t i = 0; i < g.numPoints(); ++i) {
        g.point(i, q.data());
        CHECK(a.planes.upper(q.data()) - a.sigma >= b.upper(q.data()) - 1e-12);
        CHECK(a.planes.lower(q.data()) + a.sigma <= b.lower(q.data()) + 1e-12);
      }
      // Dense random samples, with sigma.
      std::mt19937_64 rng(11);
      double worst = -1e300;
      for (int i = 0; i < 5000; ++i) {
        q[0] = std::uniform_real_distribution<double>(box.lo[0], box.hi[0])(rng);
        q[1] = std::uniform_real_distribution<double>(box.lo[1], box.hi[1])(rng);
        worst = std::max({worst, b.upper(q.data()) - a.planes.upper(q.data()),
                          a.planes.lower(q.data()) - b.lower(q.data())});
      }
      CHECK(worst <= 1e-9);
    }
    // One LP over all grid points is at least as tight as the incremental sequence.
    CHECK(theta_lp[1] <= theta_lp[0] + 1e-6);
  }
}

TEST_CASE("1-norm error variant: smaller mean gap than the inf-norm planes", "[abstraction][alg2]") {
  const SampleSet s = noisyData2d(300, 4);
  const DataDrivenBounds b(s, Norm::Inf, estimateLipschitz(s).L);
  Box box;
  box.lo = {0.0, 0.0};
  box.hi = {1.0, 1.0};
  AbstractionOptions opt;
  opt.resolution = 0.125;
  opt.mode = AbstractionMode::OneShot;
  const BoxAbstraction inf = abstractBox(b, box, opt);
  opt.error = ErrorNorm::One;
  const BoxAbstraction one = abstractBox(b, box, opt);
  const Grid g(box, one.intervals);
  double mean_inf = 0, mean_one = 0;
  std::vector<double> q(2);
  for (std::size_t i = 0; i < g.numPoints(); ++i) {
    g.point(i, q.data());
    mean_inf += inf.planes.gap(q.data());
    mean_one += one.planes.gap(q.data());
    CHECK(one.planes.upper(q.data()) >= b.upper(q.data()));
    CHECK(one.planes.lower(q.data()) <= b.lower(q.data()));
  }
  CHECK(mean_one <= mean_inf + 1e-6);
  CHECK(one.theta >= inf.theta - 1e-6);
}
