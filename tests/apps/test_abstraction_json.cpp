// JSON save/load of a piecewise-affine abstraction (apps/abstraction_json.cpp): the round trip
// gives an identical abstraction, bit for bit, and bad files are rejected with their name.
#include <string>
#include <unistd.h>  // getpid: per-process temporary names (parallel test runs)
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "abstraction/abstraction_builder.hpp"
#include "abstraction/input_scaling.hpp"
#include "abstraction/lipschitz_estimate.hpp"
#include "abstraction/partition.hpp"
#include "abstraction/preprocessing.hpp"
#include "apps/abstraction_json.hpp"
#include "core/error.hpp"

using namespace discern;
using namespace discern::abstraction;
using discern::apps::AbstractionModel;

namespace {

/// x * cos(y) with noise on [0, 3]^2, abstracted with 2 x 3 pieces.
AbstractionModel makeModel(Norm norm, AbstractionMode mode) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet raw(2);
  for (int j = 0; j < 300; ++j) {
    const double x = 3.0 * u(rng), y = 3.0 * u(rng);
    raw.add({x, y}, x * std::cos(y) + 0.01 * (2.0 * u(rng) - 1.0), 0.0, 0.01);
  }
  AbstractionModel m;
  const InputScaling scaling = InputScaling::fromData(raw, ScalingMode::DataRange);
  PreprocessOptions po;
  po.delta_q = 0.01;
  po.norm = norm;
  m.samples = preprocess(scaling.apply(raw), po).merged;
  LipschitzOptions lo;
  lo.norm = norm;
  const double L = estimateLipschitz(m.samples, lo).L;
  const DataDrivenBounds bounds(m.samples, norm, L);
  PartitionOptions opt;
  opt.pieces = {2, 3};
  opt.abstraction.resolution = 0.2;
  opt.abstraction.mode = mode;
  opt.threads = 2;
  m.pwa = abstractPartition(bounds, dataBox(m.samples), opt, scaling, po.delta_q);
  m.columns.inputs = {"x", "y"};
  m.columns.output = "f";
  m.columns.eps_p = 0.01;
  m.columns.eps_q_column = "";
  m.columns.eps_p_column = "noise";
  m.source = "samples.csv";
  return m;
}

/// Bitwise equality of doubles (so that NaN equals NaN and -0 differs from 0).
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }
bool same(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

void requireIdentical(const AbstractionModel& a, const AbstractionModel& b) {
  const PwaAbstraction &p = a.pwa, &q = b.pwa;
  CHECK(p.scaling.mode == q.scaling.mode);
  CHECK(same(p.scaling.offset, q.scaling.offset));
  CHECK(same(p.scaling.scale, q.scaling.scale));
  CHECK(p.norm == q.norm);
  CHECK(same(p.lipschitz, q.lipschitz));
  CHECK(same(p.delta_q, q.delta_q));
  CHECK(same(p.resolution, q.resolution));
  CHECK(p.pieces == q.pieces);
  CHECK(p.mode == q.mode);
  CHECK(p.error == q.error);
  CHECK(p.sigma_rule == q.sigma_rule);
  CHECK(p.shift == q.shift);
  CHECK(p.max_regions == q.max_regions);
  CHECK(same(p.band_ratio, q.band_ratio));
  CHECK(p.local_lipschitz == q.local_lipschitz);
  CHECK(p.min_points == q.min_points);
  CHECK(p.shrink_to_data == q.shrink_to_data);
  CHECK(same(p.margin, q.margin));
  CHECK(same(p.bound.lo, q.bound.lo));
  CHECK(same(p.bound.hi, q.bound.hi));
  CHECK(same(p.output_range, q.output_range));
  REQUIRE(p.regions.size() == q.regions.size());
  for (std::size_t i = 0; i < p.regions.size(); ++i) {
    const PwaRegion &r = p.regions[i], &s = q.regions[i];
    CHECK(same(r.box.lo, s.box.lo));
    CHECK(same(r.box.hi, s.box.hi));
    CHECK(same(r.S, s.S));
    CHECK(same(r.beta, s.beta));
    CHECK(r.cell == s.cell);
    CHECK(r.intervals == s.intervals);
    CHECK(same(r.planes.E_lo, s.planes.E_lo));
    CHECK(same(r.planes.E_up, s.planes.E_up));
    CHECK(same(r.planes.F_lo, s.planes.F_lo));
    CHECK(same(r.planes.F_up, s.planes.F_up));
    CHECK(same(r.theta, s.theta));
    CHECK(same(r.theta_lp, s.theta_lp));
    CHECK(same(r.sigma, s.sigma));
    CHECK(same(r.shift_up, s.shift_up));
    CHECK(same(r.shift_lo, s.shift_lo));
    CHECK(same(r.fd_band_max, s.fd_band_max));
    CHECK(same(r.lipschitz, s.lipschitz));
    CHECK(r.local_lipschitz == s.local_lipschitz);
    CHECK(same(r.lipschitz_box.lo, s.lipschitz_box.lo));
    CHECK(same(r.lipschitz_box.hi, s.lipschitz_box.hi));
    CHECK(r.lp_solves == s.lp_solves);
    CHECK(r.lp_iterations == s.lp_iterations);
    CHECK(r.stats.data_points == s.stats.data_points);
    CHECK(same(r.stats.band_mean, s.stats.band_mean));
    CHECK(same(r.stats.band_max, s.stats.band_max));
    CHECK(same(r.stats.band_mean_relative, s.stats.band_mean_relative));
    CHECK(same(r.stats.band_max_relative, s.stats.band_max_relative));
  }
  REQUIRE(a.samples.dim() == b.samples.dim());
  CHECK(same(a.samples.inputs(), b.samples.inputs()));
  CHECK(same(a.samples.outputs(), b.samples.outputs()));
  CHECK(same(a.samples.epsQ(), b.samples.epsQ()));
  CHECK(same(a.samples.epsP(), b.samples.epsP()));
  CHECK(a.columns.inputs == b.columns.inputs);
  CHECK(a.columns.output == b.columns.output);
  CHECK(same(a.columns.eps_q, b.columns.eps_q));
  CHECK(same(a.columns.eps_p, b.columns.eps_p));
  CHECK(a.columns.eps_q_column == b.columns.eps_q_column);
  CHECK(a.columns.eps_p_column == b.columns.eps_p_column);
  CHECK(a.source == b.source);
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + "discern_test_abstraction_json_" + name)).string();
}

}  // namespace

TEST_CASE("abstraction JSON: save then load gives an identical abstraction", "[apps][json]") {
  const auto [norm, mode] = GENERATE(std::pair{Norm::Inf, AbstractionMode::Incremental},
                                     std::pair{Norm::Two, AbstractionMode::OneShot},
                                     std::pair{Norm::One, AbstractionMode::OneShot});
  const AbstractionModel m = makeModel(norm, mode);
  REQUIRE(!m.pwa.regions.empty());
  const std::string path = tempPath("roundtrip.json");
  apps::saveAbstractionJson(path, m);
  CHECK(!std::filesystem::exists(path + ".tmp"));
  const AbstractionModel back = apps::loadAbstractionJson(path);
  requireIdentical(m, back);
  // The same evaluation everywhere, and the same JSON again.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < 200; ++t) {
    const double q[2] = {u(rng), u(rng)};
    double l1 = 0, u1 = 0, l2 = 0, u2 = 0;
    const bool in1 = m.pwa.evaluate(q, l1, u1), in2 = back.pwa.evaluate(q, l2, u2);
    REQUIRE(in1 == in2);
    if (in1) {
      CHECK(same(l1, l2));
      CHECK(same(u1, u2));
    }
  }
  CHECK(apps::toJson(m) == apps::toJson(back));
  std::filesystem::remove(path);
}

TEST_CASE("abstraction JSON: a refined model with certified shifts and local constants round-trips",
          "[apps][json]") {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet raw(2);
  for (int j = 0; j < 300; ++j) {
    const double x = u(rng), y = u(rng);
    raw.add({x, y}, std::sin(3.0 * x) * y, 0.0, 0.01);
  }
  BuildOptions o;
  o.shift = ShiftRule::Certified;
  o.max_regions = 6;
  o.local_lipschitz = true;
  o.threads = 2;
  const Abstraction a = build(raw, o);
  REQUIRE(a.soundness.ok);
  AbstractionModel m;
  m.pwa = a.pwa;
  m.samples = a.bounds->samples();
  m.columns.inputs = {"x", "y"};
  m.columns.output = "f";
  m.source = "refined.csv";
  bool some_local = false;
  for (const PwaRegion& r : m.pwa.regions) some_local = some_local || r.local_lipschitz;
  CHECK(some_local);
  const AbstractionModel back = apps::fromJson(apps::toJson(m));
  requireIdentical(m, back);
  CHECK(back.pwa.shift == ShiftRule::Certified);
  CHECK(back.pwa.max_regions == 6);
}

TEST_CASE("abstraction JSON: a model without the shift fields has Prop. 2's sigma", "[apps][json]") {
  const AbstractionModel m = makeModel(Norm::Inf, AbstractionMode::OneShot);
  nlohmann::json j = apps::toJson(m);
  for (const char* key : {"shift", "max_regions", "band_ratio", "local_lipschitz"}) j["parameters"].erase(key);
  for (nlohmann::json& r : j["regions"])
    for (const char* key : {"shift_up", "shift_lo", "fd_band_max", "lipschitz", "local_lipschitz", "lipschitz_box"})
      r.erase(key);
  const AbstractionModel back = apps::fromJson(j, "old.json");
  CHECK(back.pwa.shift == ShiftRule::Proposition2);
  for (const PwaRegion& r : back.pwa.regions) {
    CHECK(same(r.shift_up, r.sigma));
    CHECK(same(r.shift_lo, r.sigma));
    CHECK(same(r.lipschitz, back.pwa.lipschitz));
    CHECK(!r.local_lipschitz);
  }
}

TEST_CASE("abstraction JSON: non-finite values survive the round trip", "[apps][json]") {
  AbstractionModel m = makeModel(Norm::Inf, AbstractionMode::OneShot);
  m.pwa.regions[0].theta = std::numeric_limits<double>::infinity();
  m.pwa.regions[0].sigma = std::numeric_limits<double>::quiet_NaN();
  const AbstractionModel back = apps::fromJson(apps::toJson(m));
  requireIdentical(m, back);
}

TEST_CASE("abstraction JSON: bad files are rejected with their name", "[apps][json]") {
  const std::string path = tempPath("bad.json");
  {
    std::ofstream out(path);
    out << "{\n  \"format\": \"discern-pwa-abstraction\",\n  oops\n}\n";
  }
  try {
    apps::loadAbstractionJson(path);
    FAIL("no error");
  } catch (const core::InputError& e) {
    CHECK(std::string(e.what()).find(path) != std::string::npos);
    CHECK(std::string(e.what()).find("line 3") != std::string::npos);
  }
  nlohmann::json j = apps::toJson(makeModel(Norm::Inf, AbstractionMode::OneShot));
  j["parameters"].erase("lipschitz");
  CHECK_THROWS_AS(apps::fromJson(j, "m.json"), core::InputError);
  j = apps::toJson(makeModel(Norm::Inf, AbstractionMode::OneShot));
  j["regions"][0]["E_up"] = {1.0};
  CHECK_THROWS_AS(apps::fromJson(j, "m.json"), core::InputError);
  CHECK_THROWS_AS(apps::loadAbstractionJson(tempPath("no_such_file.json")), core::InputError);
  // Writing into a missing directory fails without leaving a file behind.
  const std::string bad = tempPath("no_dir/x.json");
  CHECK_THROWS_AS(apps::saveAbstractionJson(bad, makeModel(Norm::Inf, AbstractionMode::OneShot)), core::InputError);
  CHECK(!std::filesystem::exists(bad));
  std::filesystem::remove(path);
}
