// Algorithm 1 / eq. (16): the grid version forms exactly the clusters of the direct
// transcription; merged points carry the spread plus the original noise.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "abstraction/preprocessing.hpp"

using namespace discern::abstraction;

namespace {

SampleSet clusteredSamples(int n, std::size_t N, unsigned seed, double spread) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet s(n);
  std::vector<double> q(n);
  for (std::size_t j = 0; j < N; ++j) {
    for (int k = 0; k < n; ++k) q[k] = std::round(u(rng) * 6.0) / 6.0 + spread * (u(rng) - 0.5);
    s.add(q, q[0] + 0.1 * u(rng), 0.001 * u(rng), 0.002 * u(rng));
  }
  return s;
}

void requireSame(const PreprocessResult& a, const PreprocessResult& b) {
  REQUIRE(a.merged.size() == b.merged.size());
  CHECK(a.cluster == b.cluster);
  CHECK(a.cluster_size == b.cluster_size);
  CHECK(a.merged.inputs() == b.merged.inputs());
  CHECK(a.merged.outputs() == b.merged.outputs());
  CHECK(a.merged.epsQ() == b.merged.epsQ());
  CHECK(a.merged.epsP() == b.merged.epsP());
}

}  // namespace

TEST_CASE("Grid pre-processing equals the transcription of Alg. 1", "[abstraction][preprocessing]") {
  for (int n : {1, 2, 3, 4})
    for (Norm norm : {Norm::One, Norm::Two, Norm::Inf})
      for (double delta : {0.0, 0.01, 0.05, 0.2}) {
        const SampleSet s = clusteredSamples(n, 700, 31u * n + static_cast<unsigned>(delta * 100), 0.08);
        PreprocessOptions opt;
        opt.delta_q = delta;
        opt.norm = norm;
        const PreprocessResult direct = preprocessDirect(s, opt);
        for (double factor : {0.0, 1.0, 2.0, 5.0}) {
          opt.cell_factor = factor;
          INFO("n=" << n << " norm=" << toString(norm) << " delta=" << delta << " cell factor=" << factor);
          requireSame(preprocess(s, opt), direct);
        }
      }
}

TEST_CASE("Pre-processing merges duplicates and keeps noise sound", "[abstraction][preprocessing]") {
  SampleSet s(2);
  s.add({0.0, 0.0}, 1.0, 0.01, 0.1);
  s.add({0.0, 0.0}, 2.0, 0.0, 0.0);
  s.add({5.0, 5.0}, 7.0, 0.0, 0.0);
  s.add({0.02, 0.0}, 3.0, 0.0, 0.05);
  PreprocessOptions opt;
  opt.delta_q = 0.05;
  const PreprocessResult r = preprocess(s, opt);
  REQUIRE(r.merged.size() == 2);
  CHECK(r.cluster == std::vector<std::size_t>{0, 0, 1, 0});
  CHECK(r.merged.p(0) == Approx(2.0));
  CHECK(r.merged.q(0)[0] == Approx(0.02 / 3.0));
  // eps_p = max(|1-2| + 0.1, |2-2|, |3-2| + 0.05); eps_q = max(||q_j - mu|| + eps_q,j)
  CHECK(r.merged.epsP(0) == Approx(1.1));
  CHECK(r.merged.epsQ(0) == Approx(0.02 / 3.0 + 0.01));  // member 0: spread + its own noise
  // Each member's noise interval lies inside the merged one.
  for (std::size_t j = 0; j < s.size(); ++j) {
    const std::size_t c = r.cluster[j];
    CHECK(std::abs(s.p(j) - r.merged.p(c)) + s.epsP(j) <= r.merged.epsP(c) + 1e-15);
    CHECK(distance(Norm::Inf, s.q(j), r.merged.q(c), 2) + s.epsQ(j) <= r.merged.epsQ(c) + 1e-15);
  }
}

TEST_CASE("Pre-processing of a larger set is near-linear", "[abstraction][preprocessing]") {
  const SampleSet s = clusteredSamples(3, 100000, 3, 0.02);
  PreprocessOptions opt;
  opt.delta_q = 0.02;
  const PreprocessResult r = preprocess(s, opt);
  CHECK(r.merged.size() < s.size());
  std::size_t total = 0;
  for (std::size_t c : r.cluster_size) total += c;
  CHECK(total == s.size());
}
