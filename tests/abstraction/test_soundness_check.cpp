// The whole chain on known functions with noise: scaling, Alg. 1, (3), Prop. 1, Alg. 3 with
// Alg. 2, then the soundness check: f_lo_pwa <= f_lo_D <= f_up_D <= f_up_pwa on dense samples
// (largest violation <= 1e-9), the true function inside, theta shrinking with refinement.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <random>

#include "abstraction/input_scaling.hpp"
#include "abstraction/lipschitz_estimate.hpp"
#include "abstraction/partition.hpp"
#include "abstraction/preprocessing.hpp"
#include "abstraction/soundness_check.hpp"

using namespace discern;
using namespace discern::abstraction;

namespace {

using Fn = std::function<double(const double*)>;

/// Noisy samples of f on [lo, hi]^n: measured q within eps_q (inf-norm) of the true input,
/// measured p within eps_p of f(true q).
SampleSet sample(const Fn& f, int n, std::size_t N, double lo, double hi, double eps_q, double eps_p, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet s(n);
  std::vector<double> q(n), qm(n);
  for (std::size_t j = 0; j < N; ++j) {
    for (int k = 0; k < n; ++k) {
      q[k] = lo + (hi - lo) * u(rng);
      qm[k] = q[k] + eps_q * (2.0 * u(rng) - 1.0);
    }
    s.add(qm, f(q.data()) + eps_p * (2.0 * u(rng) - 1.0), eps_q, eps_p);
  }
  return s;
}

struct Chain {
  InputScaling scaling;
  SampleSet scaled;
  std::unique_ptr<DataDrivenBounds> bounds;
  PwaAbstraction pwa;
  SoundnessReport report;
};

Chain run(const SampleSet& raw, Norm norm, double delta_q, std::vector<int> pieces, double r,
          AbstractionMode mode = AbstractionMode::OneShot, double L_given = -1.0) {
  Chain c;
  c.scaling = InputScaling::fromData(raw, ScalingMode::DataRange);
  PreprocessOptions po;
  po.delta_q = delta_q;
  po.norm = norm;
  c.scaled = preprocess(c.scaling.apply(raw), po).merged;
  LipschitzOptions lo;
  lo.norm = norm;
  const double L = L_given >= 0 ? L_given : estimateLipschitz(c.scaled, lo).L;
  c.bounds = std::make_unique<DataDrivenBounds>(c.scaled, norm, L);
  PartitionOptions opt;
  opt.pieces = std::move(pieces);
  opt.abstraction.resolution = r;
  opt.abstraction.mode = mode;
  opt.threads = 2;
  c.pwa = abstractPartition(*c.bounds, dataBox(c.scaled), opt, c.scaling, delta_q);
  SoundnessOptions so;
  so.random_per_region = 300;
  c.report = checkSoundness(c.pwa, *c.bounds, so);
  return c;
}

double maxTheta(const PwaAbstraction& p) {
  double t = 0.0;
  for (const auto& r : p.regions) t = std::max(t, r.theta);
  return t;
}

double meanBand(const PwaAbstraction& p) {
  double s = 0.0;
  std::size_t n = 0;
  for (const auto& r : p.regions) {
    s += r.stats.band_mean * r.stats.data_points;
    n += r.stats.data_points;
  }
  return s / n;
}

}  // namespace

TEST_CASE("sin(x): sound, true function inside, theta shrinks with pieces", "[abstraction][soundness]") {
  const Fn f = [](const double* q) { return std::sin(q[0]); };
  const SampleSet raw = sample(f, 1, 400, 0.0, 6.0, 0.005, 0.02, 1);
  double prev_theta = 1e300, prev_band = 1e300;
  for (int m : {1, 2, 4, 8}) {
    for (AbstractionMode mode : {AbstractionMode::OneShot, AbstractionMode::Incremental}) {
      const Chain c = run(raw, Norm::Inf, 0.002, {m}, 0.02, mode);
      INFO("pieces=" << m << " " << c.report.worst);
      CHECK(c.report.ok);
      CHECK(c.report.max_violation <= 1e-9);
      CHECK(c.pwa.regions.size() == static_cast<std::size_t>(m));
      // The (unknown) function itself lies in the band over the domain, in raw inputs.
      for (int i = 0; i <= 1000; ++i) {
        const double x = 6.0 * i / 1000.0;
        double lo = 0, up = 0;
        if (!c.pwa.evaluateRaw(&x, lo, up)) continue;
        CHECK(lo <= f(&x));
        CHECK(up >= f(&x));
      }
      if (mode == AbstractionMode::OneShot) {
        CHECK(maxTheta(c.pwa) < prev_theta);
        CHECK(meanBand(c.pwa) < prev_band);
        prev_theta = maxTheta(c.pwa);
        prev_band = meanBand(c.pwa);
      }
    }
  }
}

TEST_CASE("|x|: sound in all three norms", "[abstraction][soundness]") {
  const Fn f = [](const double* q) { return std::abs(q[0]); };
  const SampleSet raw = sample(f, 1, 300, -1.0, 1.0, 0.0, 0.01, 2);
  for (Norm norm : {Norm::One, Norm::Two, Norm::Inf}) {
    const Chain c = run(raw, norm, 0.0, {3}, 0.05);
    INFO(c.report.worst);
    CHECK(c.report.max_violation <= 1e-9);
    CHECK(c.report.data_checked == c.scaled.size());
  }
}

TEST_CASE("x*cos(y): sound with pieces per dimension, regions hug the data", "[abstraction][soundness]") {
  const Fn f = [](const double* q) { return q[0] * std::cos(q[1]); };
  // Data on an L-shaped set: [0,2]x[0,0.9] and [0,0.9]x[0.9,2]; the cell around [1,2]x[1,2] is empty.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet raw(2);
  for (int j = 0; j < 900; ++j) {
    double q[2] = {2.0 * u(rng), 0.9 * u(rng)};
    if (j % 3 == 0) q[0] = 0.9 * u(rng), q[1] = 0.9 + 1.1 * u(rng);
    if (j == 1) q[0] = 0.0, q[1] = 0.0;  // data box exactly [0,2]^2: cells split at 1
    if (j == 2) q[0] = 2.0, q[1] = 0.5;
    if (j == 3) q[0] = 0.5, q[1] = 2.0;
    raw.add(std::span<const double>(q, 2), f(q) + 0.01 * (2 * u(rng) - 1), 0.0, 0.01);
  }
  for (Norm norm : {Norm::Two, Norm::Inf}) {
    const Chain c = run(raw, norm, 0.01, {2, 2}, 0.1);
    INFO(c.report.worst);
    CHECK(c.report.max_violation <= 1e-9);
    REQUIRE(c.pwa.regions.size() == 3);  // the empty cell is dropped
    std::size_t counted = 0;
    for (const auto& r : c.pwa.regions) {
      CHECK(r.stats.data_points > 0);
      CHECK(r.S.size() == 8);
      CHECK(r.stats.band_max >= r.stats.band_mean);
      counted += r.stats.data_points;
      // shrunk: inside the cell, and within the data box + margin
      for (int k = 0; k < 2; ++k) CHECK(r.box.hi[k] - r.box.lo[k] <= 0.5 + 1e-12);
    }
    CHECK(counted == c.scaled.size());
    // A point of the empty cell is outside the domain.
    const double empty_cell[2] = {1.8, 1.8};
    double lo = 0, up = 0;
    CHECK_FALSE(c.pwa.evaluateRaw(empty_cell, lo, up));
    // Raw-input regions give the same bounds (up to rounding).
    const PwaRegion rr = c.pwa.rawRegion(0);
    double qs[2], qr[2];
    for (int k = 0; k < 2; ++k) qs[k] = 0.5 * (c.pwa.regions[0].box.lo[k] + c.pwa.regions[0].box.hi[k]);
    c.pwa.scaling.toRaw(qs, qr);
    CHECK(rr.planes.upper(qr) == Approx(c.pwa.regions[0].planes.upper(qs)).margin(1e-9));
    CHECK(rr.box.contains(qr));
  }
}

TEST_CASE("A smooth 4-D function with input and output noise", "[abstraction][soundness]") {
  const Fn f = [](const double* q) { return std::sin(q[0]) + 0.5 * q[1] * q[2] - 0.3 * std::cos(q[3]); };
  const SampleSet raw = sample(f, 4, 2000, 0.0, 2.0, 0.002, 0.02, 5);
  double prev = 1e300;
  for (int m : {1, 2}) {
    const Chain c = run(raw, Norm::Inf, 0.01, {m, m, m, m}, 0.25, AbstractionMode::Incremental);
    INFO("pieces=" << m << " " << c.report.worst);
    CHECK(c.report.max_violation <= 1e-9);
    CHECK(c.report.points_checked > 1000);
    CHECK(meanBand(c.pwa) < prev);
    prev = meanBand(c.pwa);
  }
}

TEST_CASE("The check catches a wrong abstraction", "[abstraction][soundness]") {
  const Fn f = [](const double* q) { return std::sin(3.0 * q[0]); };
  const SampleSet raw = sample(f, 1, 200, 0.0, 1.0, 0.0, 0.0, 6);
  Chain c = run(raw, Norm::Inf, 0.0, {2}, 0.05);
  REQUIRE(c.report.ok);
  // Push the upper plane of region 1 1e-6 below f_up_D at its lower corner (a checked point).
  const double* corner = c.pwa.regions[1].box.lo.data();
  c.pwa.regions[1].planes.F_up -= c.pwa.regions[1].planes.upper(corner) - c.bounds->upper(corner) + 1e-6;
  const SoundnessReport bad = checkSoundness(c.pwa, *c.bounds);
  CHECK_FALSE(bad.ok);
  CHECK(bad.upper_violation > 1e-9);
  CHECK(bad.worst.find("region 1") != std::string::npos);
}
