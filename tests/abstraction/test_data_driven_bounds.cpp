// Prop. 1 / eq. (2) with per-point eps_t: k-d tree queries equal the brute-force min/max
// exactly; the bounds sandwich a known function.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/lipschitz_estimate.hpp"
#include "core/error.hpp"

using namespace discern;
using namespace discern::abstraction;

TEST_CASE("Tree queries equal brute force (three norms, several n, noise)", "[abstraction][bounds]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n : {1, 2, 4, 6})
    for (Norm norm : {Norm::One, Norm::Two, Norm::Inf}) {
      SampleSet s(n);
      std::vector<double> q(n);
      for (int j = 0; j < 800; ++j) {
        double f = 0.0;
        for (int k = 0; k < n; ++k) {
          q[k] = u(rng);
          f += std::cos(2.0 * q[k]) * (k + 1);
        }
        s.add(q, f, 0.001 * u(rng), 0.01 * u(rng));
      }
      LipschitzOptions lo_opt;
      lo_opt.norm = norm;
      const double L = estimateLipschitz(s, lo_opt).L;  // (3): makes the data consistent
      const DataDrivenBounds b(s, norm, L, BoundsOptions{8, 2});
      const std::size_t m = 300;
      std::vector<double> qs(m * n), up(m), lo(m);
      for (auto& v : qs) v = 1.4 * u(rng) - 0.2;  // inside and outside the data box
      b.upper(qs.data(), m, up.data());
      b.lower(qs.data(), m, lo.data());
      for (std::size_t i = 0; i < m; ++i) {
        INFO("n=" << n << " norm=" << toString(norm) << " i=" << i);
        CHECK(up[i] == b.upperBruteForce(qs.data() + i * n));
        CHECK(lo[i] == b.lowerBruteForce(qs.data() + i * n));
        CHECK(lo[i] <= up[i]);
      }
    }
}

TEST_CASE("Per-point eps_t = eps_p + (L+1) eps_q enters each cone", "[abstraction][bounds]") {
  SampleSet s(1);
  s.add({0.0}, 1.0, 0.1, 0.2);
  s.add({1.0}, 2.0, 0.0, 0.0);
  const DataDrivenBounds b(s, Norm::Inf, 2.0);
  CHECK(b.epsT(0) == Approx(0.2 + 3.0 * 0.1));
  const double q0 = 0.0;
  CHECK(b.upper(&q0) == Approx(1.5));        // min(1 + 0.5, 2 + 2)
  CHECK(b.lower(&q0) == Approx(0.5));        // max(1 - 0.5, 2 - 2)
  const double q1 = 0.75;
  CHECK(b.upper(&q1) == Approx(2.5));        // min(1.5 + 1.5, 2 + 0.5)
  CHECK(b.lower(&q1) == Approx(1.5));        // max(0.5 - 1.5, 2 - 0.5)
  CHECK_THROWS_AS(DataDrivenBounds(s, Norm::Inf, -1.0), core::InputError);
  CHECK_THROWS_AS(DataDrivenBounds(s, Norm::Inf, std::numeric_limits<double>::infinity()), core::InputError);
}

TEST_CASE("Data-driven bounds sandwich sin(x) with noisy samples", "[abstraction][bounds]") {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double ep = 0.05, eq = 0.01;
  SampleSet s(1);
  for (int j = 0; j < 400; ++j) {
    const double x = 6.0 * u(rng);
    const double xm = x + eq * (2.0 * u(rng) - 1.0);         // measured input
    s.add({xm}, std::sin(x) + ep * (2.0 * u(rng) - 1.0), eq, ep);
  }
  for (Norm norm : {Norm::One, Norm::Two, Norm::Inf}) {
    const DataDrivenBounds b(s, norm, 1.0);  // the true Lipschitz constant of sin
    for (int i = 0; i <= 2000; ++i) {
      const double x = 6.0 * i / 2000.0;
      CHECK(b.lower(&x) <= std::sin(x));
      CHECK(b.upper(&x) >= std::sin(x));
    }
  }
}
