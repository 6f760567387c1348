// The certified shift (certified_shift.hpp) against independent computations: the vertex
// maximum against enumerating the vertices, the k best cones against sorting every cone, the
// shift against dense sampling of f_D - plane (brute-force f_D), against Prop. 2's sigma, and its
// convergence to the sampled maximum as the grid is refined, within the bound of the argument.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "abstraction/certified_shift.hpp"
#include "abstraction/incremental_abstraction.hpp"
#include "abstraction/lipschitz_estimate.hpp"

using namespace discern;
using namespace discern::abstraction;

namespace {

SampleSet wavyData(int n, std::size_t N, unsigned seed, double noise) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet s(n);
  std::vector<double> q(n);
  for (std::size_t j = 0; j < N; ++j) {
    double f = 0.0;
    for (int k = 0; k < n; ++k) {
      q[k] = u(rng);
      f += std::sin(3.0 * q[k] + k) * (k + 1);
    }
    s.add(q, f + noise * (2.0 * u(rng) - 1.0), 0.0, noise);
  }
  return s;
}

Box unitBox(int n, double lo, double hi) {
  Box b;
  b.lo.assign(n, lo);
  b.hi.assign(n, hi);
  return b;
}

/// Largest f_up_D - plane_up and plane_lo - f_lo_D over the grid points, cell centres and random
/// points of the box (brute-force bounds).
std::pair<double, double> sampledExcess(const DataDrivenBounds& b, const AffinePair& planes, const Box& box,
                                        int random, unsigned seed) {
  const int n = box.dim();
  std::vector<double> pts;
  const Grid g(box, 0.05);
  std::vector<double> q(n);
  for (std::size_t i = 0; i < g.numPoints(); ++i) {
    g.point(i, q.data());
    pts.insert(pts.end(), q.begin(), q.end());
  }
  std::mt19937_64 rng(seed);
  for (int i = 0; i < random; ++i)
    for (int k = 0; k < n; ++k) pts.push_back(std::uniform_real_distribution<double>(box.lo[k], box.hi[k])(rng));
  double up = -1e300, lo = -1e300;
  for (std::size_t i = 0; i < pts.size() / n; ++i) {
    const double* p = pts.data() + i * n;
    up = std::max(up, b.upperBruteForce(p) - planes.upper(p));
    lo = std::max(lo, planes.lower(p) - b.lowerBruteForce(p));
  }
  return {up, lo};
}

}  // namespace

TEST_CASE("vertexMaximum: the closed forms equal the maximum over every vertex", "[abstraction][shift]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Norm norm : {Norm::One, Norm::Two, Norm::Inf})
    for (int n = 1; n <= 5; ++n)
      for (int trial = 0; trial < 50; ++trial) {
        std::vector<double> c(n), g(n), lo(n), hi(n);
        for (int k = 0; k < n; ++k) {
          c[k] = u(rng);
          g[k] = 3.0 * u(rng);
          lo[k] = u(rng);
          hi[k] = lo[k] + std::abs(u(rng));
        }
        const double L = 2.0 * std::abs(u(rng));
        double brute = -1e300;
        std::vector<double> v(n);
        for (unsigned mask = 0; mask < (1u << n); ++mask) {
          for (int k = 0; k < n; ++k) v[k] = ((mask >> k) & 1u) ? hi[k] : lo[k];
          brute = std::max(brute, L * distance(norm, v.data(), c.data(), n) +
                                      std::inner_product(g.begin(), g.end(), v.begin(), 0.0));
        }
        INFO("norm " << toString(norm) << " n " << n);
        CHECK(vertexMaximum(norm, L, c.data(), g.data(), lo.data(), hi.data(), n) ==
              Approx(brute).epsilon(1e-12).margin(1e-12));
      }
}

TEST_CASE("bestCones: the k lowest cones of a full sort, both sides, every norm", "[abstraction][shift]") {
  const SampleSet s = wavyData(3, 300, 2, 0.05);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (Norm norm : {Norm::One, Norm::Two, Norm::Inf}) {
    const DataDrivenBounds b(s, norm, 4.0);
    std::vector<std::size_t> best;
    for (int trial = 0; trial < 30; ++trial) {
      const double q[3] = {u(rng), u(rng), u(rng)};
      for (bool upper : {true, false})
        for (int k : {1, 3, 7}) {
          std::vector<double> value(s.size());
          for (std::size_t j = 0; j < s.size(); ++j) {
            const double d = 4.0 * distance(norm, q, s.q(j), 3);
            value[j] = upper ? s.p(j) + b.epsT(j) + d : -(s.p(j) - b.epsT(j) - d);
          }
          std::vector<double> sorted = value;
          std::sort(sorted.begin(), sorted.end());
          b.bestCones(q, upper, k, best);
          REQUIRE(best.size() == static_cast<std::size_t>(k));
          for (int i = 0; i < k; ++i) CHECK(value[best[i]] == sorted[i]);
          CHECK(value[best[0]] == (upper ? b.upper(q) : -b.lower(q)));
        }
    }
  }
}

TEST_CASE("certified shift: no dense sample exceeds it, and it is at most sigma", "[abstraction][shift]") {
  for (int n : {1, 2, 3}) {
    const SampleSet s = wavyData(n, 60 * n * n, 10 + n, 0.02);
    for (Norm norm : {Norm::Inf, Norm::One, Norm::Two}) {
      LipschitzOptions lo;
      lo.norm = norm;
      const DataDrivenBounds b(s, norm, estimateLipschitz(s, lo).L);
      const Box box = unitBox(n, 0.1, 0.8);
      AbstractionOptions opt;
      opt.resolution = 0.25;
      opt.shift = ShiftRule::Certified;
      const BoxAbstraction a = abstractBox(b, box, opt);
      INFO("n " << n << " norm " << toString(norm));
      // The certified shifts are each side's own and never above sigma.
      CHECK(a.shift_up <= a.sigma);
      CHECK(a.shift_lo <= a.sigma);
      CHECK(a.certified.upper >= a.certified.upper_found);
      CHECK(a.certified.lower >= a.certified.lower_found);
      // The branch and bound stopped within its tolerance, so the certified value is below
      // sigma + tolerance too (the true maximum is at most sigma, Prop. 2).
      const ShiftOptions so;
      const double tol = so.absolute_tolerance + so.relative_tolerance * a.theta_lp;
      CHECK(a.certified.upper <= a.sigma + tol);
      CHECK(a.certified.lower <= a.sigma + tol);
      // Dense brute-force samples of the shifted planes.
      const auto [up, low] = sampledExcess(b, a.planes, box, 3000, 5);
      CHECK(up <= 1e-12);
      CHECK(low <= 1e-12);
      // The planes before the shift: the shift covers every sampled excess, and the branch and
      // bound found a point (checked by brute force) within the tolerance of it.
      AffinePair before = a.planes;
      before.F_up -= a.shift_up;
      before.F_lo += a.shift_lo;
      const auto [up0, low0] = sampledExcess(b, before, box, 3000, 6);
      CHECK(up0 <= a.shift_up + 1e-12);
      CHECK(low0 <= a.shift_lo + 1e-12);
      REQUIRE(a.certified.converged);
      const double* at_up = a.certified.upper_at.data();
      const double* at_lo = a.certified.lower_at.data();
      CHECK(b.upperBruteForce(at_up) - before.upper(at_up) == Approx(a.certified.upper_found).margin(1e-12));
      CHECK(before.lower(at_lo) - b.lowerBruteForce(at_lo) == Approx(a.certified.lower_found).margin(1e-12));
      CHECK(a.certified.upper <= a.certified.upper_found + tol);
      CHECK(a.certified.lower <= a.certified.lower_found + tol);
    }
  }
}

TEST_CASE("certified shift: the bound of the grid cells tends to the sampled maximum", "[abstraction][shift]") {
  // Without splitting, a cell of side h bounds the excess within (L + ||E||_1) h / 2 of its
  // value at the centre (inf-norm): the cone lowest at the centre c rises at most L h / 2 from
  // f_up_D(c) at a vertex, and the plane moves at most ||E||_1 h / 2.
  const SampleSet s = wavyData(2, 200, 21, 0.01);
  const DataDrivenBounds b(s, Norm::Inf, estimateLipschitz(s).L);
  const Box box = unitBox(2, 0.0, 1.0);
  AbstractionOptions opt;
  opt.resolution = 0.25;
  const BoxAbstraction a = abstractBox(b, box, opt);  // planes + sigma (Prop. 2)
  AffinePair planes = a.planes;
  planes.F_up -= a.shift_up;
  planes.F_lo += a.shift_lo;
  const auto [sampled_up, sampled_lo] = sampledExcess(b, planes, box, 20000, 9);
  ShiftOptions so;
  so.max_splits = 0;
  double previous = 1e300;
  for (double r : {0.25, 0.125, 0.0625, 0.03125, 0.015625}) {
    const Grid g(box, r);
    const ShiftResult sh = certifiedShift(b, planes, g, so);
    const double slack = (b.lipschitz() + std::abs(planes.E_up[0]) + std::abs(planes.E_up[1])) * r / 2;
    INFO("r " << r);
    CHECK(sh.upper >= sampled_up - 1e-12);
    CHECK(sh.upper <= sampled_up + slack + 1e-9);
    CHECK(sh.upper <= previous + 1e-12);  // halving the cells never loosens the bound
    previous = sh.upper;
    CHECK(sh.lower >= sampled_lo - 1e-12);
  }
  // With the branch and bound the certified value meets the excess at a point within its
  // tolerance (the point checked by brute force); samples never exceed it.
  so.max_splits = 100000;
  so.relative_tolerance = 0.0;
  so.absolute_tolerance = 1e-4;
  const ShiftResult fine = certifiedShift(b, planes, Grid(box, 0.25), so);
  REQUIRE(fine.converged);
  CHECK(fine.upper >= sampled_up - 1e-12);
  CHECK(b.upperBruteForce(fine.upper_at.data()) - planes.upper(fine.upper_at.data()) ==
        Approx(fine.upper_found).margin(1e-12));
  CHECK(fine.upper <= fine.upper_found + 1e-4);
  CHECK(fine.upper_found >= sampled_up - 1e-12);
}
