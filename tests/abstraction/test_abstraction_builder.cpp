// abstraction::build, the one entry point of the pipeline, against the same pipeline run step
// by step (InputScaling, preprocess, estimateLipschitz, DataDrivenBounds, abstractPartition,
// checkSoundness): equal bounds and piecewise-affine bounds at random points, for per-sample
// and box input noise; the sandwich f_lo_pwa <= f_lo_D <= f_up_D <= f_up_pwa at dense points
// with Prop. 1 evaluated by brute force; bad options name the samples.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "abstraction/abstraction_builder.hpp"
#include "abstraction/lipschitz_estimate.hpp"
#include "abstraction/partition.hpp"
#include "abstraction/preprocessing.hpp"
#include "core/error.hpp"

using namespace discern::abstraction;

namespace {

/// f(x, y) = sin(x) + x y / 4 on [0, 3] x [10, 20] (raw units of different scales), output noise
/// 0.02, input noise eps_q per sample.
SampleSet synthetic(std::size_t n, double eps_q, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, 3.0), uy(10.0, 20.0), noise(-0.02, 0.02);
  SampleSet s(2);
  s.input_names = {"x", "y"};
  s.output_name = "f";
  for (std::size_t j = 0; j < n; ++j) {
    const double x = ux(rng), y = uy(rng);
    s.add({x, y}, std::sin(x) + x * y / 4.0 + noise(rng), eps_q, 0.02);
  }
  return s;
}

/// Random raw points over the data's box, widened a little (some fall outside the domain).
std::vector<std::vector<double>> randomPoints(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-0.2, 3.2), uy(9.5, 20.5);
  std::vector<std::vector<double>> pts;
  for (std::size_t j = 0; j < n; ++j) pts.push_back({ux(rng), uy(rng)});
  return pts;
}

BuildOptions smallOptions() {
  BuildOptions o;
  o.norm = Norm::Inf;
  o.delta_q = 0.02;
  o.pieces = {3, 2};
  o.resolution = 0.2;
  o.margin = 0.05;
  o.threads = 1;
  return o;
}

/// The same bounds, piecewise-affine bounds and domain at `points` (raw inputs).
void checkSameAt(const std::vector<std::vector<double>>& points, const InputScaling& scaling,
                 const DataDrivenBounds& b1, const PwaAbstraction& p1, const DataDrivenBounds& b2,
                 const PwaAbstraction& p2) {
  std::vector<double> q(2);
  int inside = 0;
  for (const auto& raw : points) {
    scaling.toScaled(raw.data(), q.data());
    CHECK(b1.lower(q.data()) == b2.lower(q.data()));
    CHECK(b1.upper(q.data()) == b2.upper(q.data()));
    double l1 = 0, u1 = 0, l2 = 0, u2 = 0;
    const bool in1 = p1.evaluate(q.data(), l1, u1), in2 = p2.evaluate(q.data(), l2, u2);
    REQUIRE(in1 == in2);
    if (!in1) continue;
    ++inside;
    CHECK(l1 == l2);
    CHECK(u1 == u2);
  }
  CHECK(inside > static_cast<int>(points.size()) / 2);
}

}  // namespace

TEST_CASE("build equals the step-by-step pipeline (per-sample input noise)", "[abstraction][builder]") {
  const SampleSet raw = synthetic(400, 0.01, 7);
  const BuildOptions o = smallOptions();
  const Abstraction a = build(raw, o);

  // Step by step.
  const InputScaling scaling = InputScaling::fromData(raw, ScalingMode::DataRange);
  PreprocessOptions po;
  po.delta_q = o.delta_q;
  po.norm = o.norm;
  const SampleSet merged = preprocess(scaling.apply(raw), po).merged;
  LipschitzOptions lo;
  lo.norm = o.norm;
  const double L = estimateLipschitz(merged, lo).upper_bound;
  const DataDrivenBounds bounds(merged, o.norm, L);
  PartitionOptions opt;
  opt.pieces = o.pieces;
  opt.margin = o.margin;
  opt.threads = 1;
  opt.abstraction.resolution = o.resolution;
  const PwaAbstraction pwa = abstractPartition(bounds, dataBox(merged), opt, scaling, o.delta_q);

  CHECK(a.raw_points == raw.size());
  CHECK(a.merged_points == merged.size());
  CHECK(a.merged_points < raw.size());  // Alg. 1 merged some samples
  CHECK(a.lipschitz_estimated);
  CHECK(a.lipschitz == L);
  CHECK(a.scaling.scale == scaling.scale);
  CHECK(a.pwa.regions.size() == pwa.regions.size());
  checkSameAt(randomPoints(2000, 11), scaling, *a.bounds, a.pwa, bounds, pwa);
  const SoundnessReport rep = checkSoundness(pwa, bounds);
  CHECK(a.soundness.ok);
  CHECK(a.soundness.max_violation == rep.max_violation);
}

TEST_CASE("build equals the step-by-step pipeline (a raw noise box, given L factor, bound margin)",
          "[abstraction][builder]") {
  const SampleSet raw = synthetic(300, 0.0, 8);
  BuildOptions o = smallOptions();
  o.norm = Norm::Two;
  o.input_noise = {0.03, 0.2};  // raw units of x and y
  o.lipschitz_factor = 1.5;
  o.bound_margin = 0.1;
  o.mode = AbstractionMode::OneShot;
  const Abstraction a = build(raw, o);

  const InputScaling scaling = InputScaling::fromData(raw, ScalingMode::DataRange);
  // The scaled box: corners (+-0.03 / 3, +-0.2 / 10) up to the data's exact widths.
  const double e = std::hypot(0.03 / scaling.scale[0], 0.2 / scaling.scale[1]);
  CHECK(a.eps_q_scaled == Approx(e).epsilon(1e-15));
  SampleSet scaled(2);
  std::vector<double> q(2);
  for (std::size_t j = 0; j < raw.size(); ++j) {
    q[0] = (raw.q(j)[0] - scaling.offset[0]) / scaling.scale[0];
    q[1] = (raw.q(j)[1] - scaling.offset[1]) / scaling.scale[1];
    scaled.add(q, raw.p(j), a.eps_q_scaled, raw.epsP(j));
  }
  PreprocessOptions po;
  po.delta_q = o.delta_q;
  po.norm = o.norm;
  const SampleSet merged = preprocess(scaled, po).merged;
  LipschitzOptions lo;
  lo.norm = o.norm;
  const double L = 1.5 * estimateLipschitz(merged, lo).upper_bound;
  const DataDrivenBounds bounds(merged, o.norm, L);
  Box box = dataBox(merged);
  for (int k = 0; k < 2; ++k) {
    box.lo[k] -= 0.1;
    box.hi[k] += 0.1;
  }
  PartitionOptions opt;
  opt.pieces = o.pieces;
  opt.margin = o.margin;
  opt.threads = 1;
  opt.abstraction.resolution = o.resolution;
  opt.abstraction.mode = AbstractionMode::OneShot;
  const PwaAbstraction pwa = abstractPartition(bounds, box, opt, scaling, o.delta_q);

  CHECK(a.lipschitz == L);
  CHECK(a.pwa.bound.lo == box.lo);
  CHECK(a.pwa.bound.hi == box.hi);
  checkSameAt(randomPoints(2000, 12), scaling, *a.bounds, a.pwa, bounds, pwa);
  CHECK(a.soundness.ok);
}

TEST_CASE("build: the sandwich holds at dense points (Prop. 1 by brute force)", "[abstraction][builder]") {
  const SampleSet raw = synthetic(250, 0.005, 9);
  for (const Norm norm : {Norm::Inf, Norm::One, Norm::Two}) {
    BuildOptions o = smallOptions();
    o.norm = norm;
    o.pieces = {2, 2};
    const Abstraction a = build(raw, o);
    REQUIRE(a.soundness.ok);
    int inside = 0;
    std::vector<double> q(2);
    for (int i = 0; i <= 60; ++i)
      for (int k = 0; k <= 60; ++k) {
        const double s[2] = {i / 60.0, k / 60.0};
        double lo_pwa = 0, up_pwa = 0;
        if (!a.pwa.evaluate(s, lo_pwa, up_pwa)) continue;
        ++inside;
        const double lo_d = a.bounds->lowerBruteForce(s), up_d = a.bounds->upperBruteForce(s);
        CHECK(lo_pwa <= lo_d + 1e-9);
        CHECK(lo_d <= up_d + 1e-9);
        CHECK(up_d <= up_pwa + 1e-9);
      }
    CHECK(inside > 1500);  // most of the 61 x 61 grid lies in the domain
  }
}

TEST_CASE("build: a given L, a separate partition stage, errors naming the samples", "[abstraction][builder]") {
  const SampleSet raw = synthetic(200, 0.0, 10);
  BuildOptions o = smallOptions();
  o.lipschitz = 40.0;
  o.source = "samples.csv";
  Abstraction a = buildBounds(raw, o);
  CHECK_FALSE(a.lipschitz_estimated);
  CHECK(a.lipschitz == 40.0);
  CHECK(a.pwa.regions.empty());
  // Two partitions of the same data.
  buildPwa(a, o);
  const std::size_t six = a.pwa.regions.size();
  o.pieces = {1, 1};
  buildPwa(a, o);
  CHECK(a.pwa.regions.size() == 1);
  CHECK(six > 1);
  CHECK(a.soundness.ok);

  BuildOptions bad = o;
  bad.input_noise = {0.1};  // two inputs
  CHECK_THROWS_WITH(build(raw, bad), Catch::Contains("samples.csv") && Catch::Contains("one per input"));
  CHECK_THROWS_WITH(build(SampleSet(2), o), Catch::Contains("samples.csv") && Catch::Contains("no samples"));
  // Inputs 1e-310 apart (Alg. 1 with delta_q = 0 merges only equal ones) with outputs 1 apart:
  // the slope of (3) overflows to infinity.
  SampleSet clash(1);
  clash.add({0.0}, 0.0);
  clash.add({1e-310}, 1.0);
  clash.add({1.0}, 0.5);
  BuildOptions est;
  est.source = "clash.csv";
  CHECK_THROWS_WITH(build(clash, est), Catch::Contains("clash.csv") && Catch::Contains("infinite"));
  CHECK_THROWS_AS(build(clash, est), discern::core::InputError);
}
