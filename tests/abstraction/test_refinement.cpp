// Adaptive refinement (refinement.hpp) through the builder: the band follows the data-driven
// band on a smooth 2-D function, the domain covers the data box, the true function stays
// inside (with a Lipschitz constant bounding its gradient), every sample lies in a region, the
// split input is the one along which the function varies, and on data along a curve the
// regions leave out the empty space around it. Local Lipschitz constants (local_lipschitz.hpp)
// keep the sandwich of their own bounds.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "abstraction/abstraction_builder.hpp"
#include "abstraction/informativeness.hpp"
#include "abstraction/partition.hpp"

using namespace discern;
using namespace discern::abstraction;

namespace {

double smooth(double a, double b) { return std::tanh(2.0 * a) * std::cos(1.5 * b) + 0.3 * a * b; }

SampleSet smoothSamples(std::size_t N, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SampleSet s(2);
  for (std::size_t j = 0; j < N; ++j) {
    const double a = u(rng), b = u(rng);
    s.add({a, b}, smooth(a, b));
  }
  return s;
}

/// An inf-norm Lipschitz constant of `smooth` on [-1, 1]^2 in raw units: max ||grad f||_1 on a
/// fine grid plus the grid's own error (the gradient's Lipschitz constant, bounded by 10, times
/// half the grid step), then doubled for the scaling of [-1, 1] to [0, 1].
double smoothLipschitzScaled() {
  double g = 0.0;
  const int m = 400;
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= m; ++j) {
      const double a = -1.0 + 2.0 * i / m, b = -1.0 + 2.0 * j / m;
      const double sech2 = 1.0 / std::pow(std::cosh(2.0 * a), 2);
      const double fa = 2.0 * sech2 * std::cos(1.5 * b) + 0.3 * b;
      const double fb = -1.5 * std::tanh(2.0 * a) * std::sin(1.5 * b) + 0.3 * a;
      g = std::max(g, std::abs(fa) + std::abs(fb));
    }
  return 2.0 * (g + 10.0 * 2.0 / m);
}

std::vector<double> uniformPoints(const Box& box, std::size_t m, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> pts(m * box.dim());
  for (std::size_t i = 0; i < m; ++i)
    for (int k = 0; k < box.dim(); ++k) pts[i * box.dim() + k] = box.lo[k] + (box.hi[k] - box.lo[k]) * u(rng);
  return pts;
}

BuildOptions refined(int max_regions) {
  BuildOptions o;
  o.shift = ShiftRule::Certified;
  o.max_regions = max_regions;
  o.min_intervals = 2;
  o.threads = 2;
  return o;
}

}  // namespace

TEST_CASE("refinement: on a smooth 2-D function the band follows f_D and the domain covers the data box",
          "[abstraction][refinement]") {
  const SampleSet raw = smoothSamples(400, 1);
  const Abstraction a = build(raw, refined(64));
  REQUIRE(a.soundness.ok);
  CHECK(a.soundness.max_violation <= 0.0);
  CHECK(a.pwa.regions.size() == 64);
  const Box box = dataBox(a.bounds->samples());
  const std::vector<double> pts = uniformPoints(box, 3000, 2);
  const BandComparison c = compareBands(a.pwa, *a.bounds, pts.data(), 3000);
  INFO("band " << c.band.mean << " f_D band " << c.fd_band.mean << " inside " << c.inside);
  CHECK(c.band.mean <= 3.0 * c.fd_band.mean);
  CHECK(c.inside >= 2910);  // 97 %
  // The same measure with Prop. 2's sigma on the same partition rule is wider.
  BuildOptions p = refined(64);
  p.shift = ShiftRule::Proposition2;
  const Abstraction b = build(raw, p);
  REQUIRE(b.soundness.ok);
  CHECK(compareBands(b.pwa, *b.bounds, pts.data(), 3000).band.mean > c.band.mean);
}

TEST_CASE("refinement: the true function stays inside, every sample in a region, the budget kept",
          "[abstraction][refinement]") {
  const SampleSet raw = smoothSamples(300, 3);
  for (int budget : {1, 5, 24}) {
    BuildOptions o = refined(budget);
    o.lipschitz = smoothLipschitzScaled();
    const Abstraction a = build(raw, o);
    INFO("budget " << budget);
    REQUIRE(a.soundness.ok);
    CHECK(static_cast<int>(a.pwa.regions.size()) <= budget);
    std::size_t in_stats = 0;
    for (const PwaRegion& r : a.pwa.regions) in_stats += r.stats.data_points;
    CHECK(in_stats == a.merged_points);
    for (std::size_t j = 0; j < raw.size(); ++j) {
      double lo = 0, up = 0;
      REQUIRE(a.pwa.evaluateRaw(raw.q(j), lo, up));
    }
    // Dense points of the domain: f_lo_pwa <= f <= f_up_pwa.
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = -1e300;
    int inside = 0;
    for (int i = 0; i < 20000; ++i) {
      const double q[2] = {u(rng), u(rng)};
      double lo = 0, up = 0;
      if (!a.pwa.evaluateRaw(q, lo, up)) continue;
      ++inside;
      const double f = smooth(q[0], q[1]);
      worst = std::max({worst, lo - f, f - up});
    }
    CHECK(inside > 15000);
    CHECK(worst <= 1e-9);
  }
}

TEST_CASE("refinement: splits along the input the function varies with", "[abstraction][refinement]") {
  // f(a, b) = sin(6 b) on dense samples: while the curvature in b dominates the band, every
  // split is across b, so every region spans the whole a range.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet raw(2);
  for (int j = 0; j < 1000; ++j) {
    const double a = u(rng), b = u(rng);
    raw.add({a, b}, std::sin(6.0 * b));
  }
  const Abstraction a = build(raw, refined(4));
  REQUIRE(a.soundness.ok);
  REQUIRE(a.pwa.regions.size() == 4);
  const Box data = dataBox(a.bounds->samples());
  for (const PwaRegion& r : a.pwa.regions) {
    CHECK(r.box.hi[0] - r.box.lo[0] >= 0.9 * (data.hi[0] - data.lo[0]));
    CHECK(r.box.hi[1] - r.box.lo[1] <= 0.5 * (data.hi[1] - data.lo[1]));
  }
}

TEST_CASE("refinement: regions leave out the empty space around data on a curve", "[abstraction][refinement]") {
  // Samples near the curve b = a^2: the data box is mostly empty. The refined domain covers
  // every sample but a small share of the box, and its band at the samples is far below the one
  // of a single region over the box.
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet raw(2);
  for (int j = 0; j < 600; ++j) {
    const double a = u(rng), b = a * a + 0.01 * (2.0 * u(rng) - 1.0);
    raw.add({a, b}, std::sin(4.0 * a) + b, 0.0, 0.001);
  }
  const Abstraction one = build(raw, refined(1));
  const Abstraction many = build(raw, refined(32));
  REQUIRE(one.soundness.ok);
  REQUIRE(many.soundness.ok);
  std::vector<double> pts(raw.size() * 2);
  for (std::size_t j = 0; j < raw.size(); ++j) many.scaling.toScaled(raw.q(j), pts.data() + 2 * j);
  const Informativeness i1 = assessInformativeness(one.pwa, *one.bounds, pts.data(), raw.size());
  const Informativeness i32 = assessInformativeness(many.pwa, *many.bounds, pts.data(), raw.size());
  CHECK(i1.coverage > 0.99);
  CHECK(i32.coverage < 0.35);
  CHECK(i32.at_points.outside == 0);
  CHECK(i32.at_points.band.mean < 0.25 * i1.at_points.band.mean);
}

TEST_CASE("refinement with local Lipschitz constants: each region sandwiches its own bounds",
          "[abstraction][refinement][local]") {
  // f = a^4 + b: steep near a = 1, flat near a = 0. Dense noise-free samples; the local constants
  // are below the global one where f is flat, and the true function stays inside the band (the
  // samples are dense enough for (3) to reach the local slopes within the factor 1.2).
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet raw(2);
  for (int j = 0; j < 900; ++j) {
    const double a = u(rng), b = u(rng);
    raw.add({a, b}, std::pow(a, 4) + b);
  }
  BuildOptions o = refined(12);
  o.local_lipschitz = true;
  o.lipschitz_factor = 1.2;
  const Abstraction a = build(raw, o);
  REQUIRE(a.soundness.ok);
  int local = 0;
  double smallest = 1e300;
  for (const PwaRegion& r : a.pwa.regions) {
    if (!r.local_lipschitz) continue;
    ++local;
    CHECK(r.lipschitz <= a.lipschitz * (1.0 + 1e-12));
    smallest = std::min(smallest, r.lipschitz);
  }
  CHECK(local >= 6);
  CHECK(smallest < 0.5 * a.lipschitz);
  double worst = -1e300;
  for (int i = 0; i < 20000; ++i) {
    const double q[2] = {u(rng), u(rng)};
    double lo = 0, up = 0;
    if (!a.pwa.evaluateRaw(q, lo, up)) continue;
    const double f = std::pow(q[0], 4) + q[1];
    worst = std::max({worst, lo - f, f - up});
  }
  CHECK(worst <= 1e-9);
}
