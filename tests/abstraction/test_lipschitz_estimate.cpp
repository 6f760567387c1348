// Eq. (3): the pruned, multithreaded k-d tree search equals the brute-force maximum exactly.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "abstraction/lipschitz_estimate.hpp"

using namespace discern::abstraction;

namespace {

SampleSet randomSamples(int n, std::size_t N, unsigned seed, bool noise, bool clustered) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet s(n);
  std::vector<double> q(n);
  for (std::size_t j = 0; j < N; ++j) {
    double f = 0.0;
    for (int k = 0; k < n; ++k) {
      q[k] = clustered ? std::round(u(rng) * 4.0) / 4.0 + 0.01 * u(rng) : u(rng);
      f += std::sin(3.0 * q[k] + k);
    }
    f += 0.05 * (u(rng) - 0.5);
    s.add(q, f, noise ? 0.002 * u(rng) : 0.0, noise ? 0.01 * u(rng) : 0.0);
  }
  return s;
}

}  // namespace

TEST_CASE("Lipschitz estimate equals brute force (random data, several n, three norms)", "[abstraction][lipschitz]") {
  for (int n : {1, 2, 3, 5})
    for (Norm norm : {Norm::One, Norm::Two, Norm::Inf})
      for (bool noise : {false, true})
        for (bool clustered : {false, true}) {
          const SampleSet s = randomSamples(n, 600, 17u * n + noise + 2 * clustered, noise, clustered);
          const LipschitzResult bf = estimateLipschitzBruteForce(s, norm);
          for (int threads : {1, 2}) {
            LipschitzOptions opt;
            opt.norm = norm;
            opt.threads = threads;
            opt.leaf_size = 8;
            const LipschitzResult r = estimateLipschitz(s, opt);
            INFO("n=" << n << " norm=" << toString(norm) << " noise=" << noise << " threads=" << threads);
            CHECK(r.L == bf.L);
            CHECK(pairSlope(s, r.first, r.second, norm) == r.L);
            CHECK(r.pairs_evaluated < bf.pairs_evaluated);
          }
        }
}

TEST_CASE("Lipschitz estimate: small and degenerate sets", "[abstraction][lipschitz]") {
  SampleSet s(2);
  CHECK(estimateLipschitz(s).L == 0.0);
  s.add({0.0, 0.0}, 1.0);
  CHECK(estimateLipschitz(s).L == 0.0);
  s.add({1.0, 0.0}, 3.0);
  CHECK(estimateLipschitz(s).L == 2.0);
  // Noise lowers the estimate as in (3): (2 - 2*0.5) / (1 + 2*0.25)
  SampleSet t(1);
  t.add({0.0}, 1.0, 0.25, 0.5);
  t.add({1.0}, 3.0, 0.25, 0.5);
  CHECK(estimateLipschitz(t).L == Approx(1.0 / 1.5));
  // Same input, different outputs, no noise: infinite (Alg. 1 is needed first).
  s.add({0.0, 0.0}, 2.0);
  LipschitzOptions opt;
  opt.norm = Norm::Two;
  CHECK(std::isinf(estimateLipschitz(s, opt).L));
  CHECK(std::isinf(estimateLipschitzBruteForce(s, Norm::Two).L));
  // Constant data: 0.
  SampleSet c(3);
  for (int i = 0; i < 50; ++i) c.add({i * 0.1, 0.0, 1.0}, 4.0);
  CHECK(estimateLipschitz(c).L == 0.0);
}

TEST_CASE("Lipschitz estimate: exact on a larger set with many ties", "[abstraction][lipschitz]") {
  // Points on a lattice with f linear: many pairs attain the maximum.
  SampleSet s(2);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) s.add({i * 0.025, j * 0.025}, 2.0 * i * 0.025 - 0.5 * j * 0.025);
  for (Norm norm : {Norm::One, Norm::Two, Norm::Inf}) {
    LipschitzOptions opt;
    opt.norm = norm;
    opt.threads = 2;
    CHECK(estimateLipschitz(s, opt).L == estimateLipschitzBruteForce(s, norm).L);
  }
}

TEST_CASE("Lipschitz estimate with a relative tolerance: upper_bound covers the maximum", "[abstraction][lipschitz]") {
  // Exactly affine 1-D data: every pair attains the maximum, so exact pruning is weak.
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet s(1);
  for (int j = 0; j < 3000; ++j) {
    const double x = u(rng);
    s.add({x}, 3.0 * x + 0.001 * std::sin(40.0 * x));
  }
  const LipschitzResult bf = estimateLipschitzBruteForce(s, Norm::Inf);
  LipschitzOptions opt;
  opt.relative_tolerance = 1e-2;
  const LipschitzResult r = estimateLipschitz(s, opt);
  CHECK(r.upper_bound >= bf.L);
  CHECK(r.L <= bf.L);
  CHECK(r.upper_bound <= 1.01 * bf.L * (1 + 1e-12));
  CHECK(r.pairs_evaluated < bf.pairs_evaluated / 2);
  opt.relative_tolerance = 0.0;
  const LipschitzResult exact = estimateLipschitz(s, opt);
  CHECK(exact.L == bf.L);
  CHECK(exact.upper_bound == bf.L);
}
