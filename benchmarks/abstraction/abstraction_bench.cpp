// Abstraction benchmark: time and memory of each stage as the data grow.
//   discern_abstraction_bench [N] [n] [pieces per dim] [resolution] [queries] [threads]
// Data: f(q) = sum_k sin(2 q_k + k) + noise on [0, 1]^n, eps_p = 0.01, eps_q = 0.001.
// Prints one table row per stage: seconds, peak RSS (MB), and the stage's key number.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "abstraction/input_scaling.hpp"
#include "abstraction/lipschitz_estimate.hpp"
#include "abstraction/partition.hpp"
#include "abstraction/preprocessing.hpp"
#include "abstraction/soundness_check.hpp"

using namespace discern::abstraction;

namespace {

double peakMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

struct Timer {
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

void row(const char* stage, double s, const char* what, double value) {
  std::printf("| %-28s | %9.3f | %8.1f | %-26s | %14.6g |\n", stage, s, peakMb(), what, value);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t N = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000;
  const int n = argc > 2 ? std::atoi(argv[2]) : 4;
  const int m = argc > 3 ? std::atoi(argv[3]) : 4;
  const double r = argc > 4 ? std::atof(argv[4]) : 0.125;
  const std::size_t Q = argc > 5 ? std::strtoull(argv[5], nullptr, 10) : 100000;
  const int threads = argc > 6 ? std::atoi(argv[6]) : 0;
  std::printf("N = %zu, n = %d, pieces = %d^n, r = %g, queries = %zu, threads = %d\n", N, n, m, r, Q, threads);
  std::printf("| %-28s | %9s | %8s | %-26s | %14s |\n", "stage", "seconds", "peak MB", "result", "value");
  std::printf("|------------------------------|-----------|----------|----------------------------|----------------|\n");

  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet raw(n);
  raw.reserve(N);
  std::vector<double> q(n);
  for (std::size_t j = 0; j < N; ++j) {
    double f = 0.0;
    for (int k = 0; k < n; ++k) {
      q[k] = u(rng);
      f += std::sin(2.0 * q[k] + k);
    }
    raw.add(q, f + 0.01 * (2.0 * u(rng) - 1.0), 0.001, 0.01);
  }
  Timer t;
  const InputScaling scaling = InputScaling::fromData(raw, ScalingMode::DataRange);
  const SampleSet scaled = scaling.apply(raw);
  row("scaling", t.seconds(), "points", static_cast<double>(scaled.size()));

  t = Timer();
  PreprocessOptions po;
  po.delta_q = 0.01;
  const SampleSet data = preprocess(scaled, po).merged;
  row("pre-processing (Alg. 1)", t.seconds(), "points after", static_cast<double>(data.size()));

  t = Timer();
  LipschitzOptions lo;
  lo.threads = threads;
  const LipschitzResult L = estimateLipschitz(data, lo);
  row("Lipschitz (3), exact", t.seconds(), "L (inf-norm)", L.L);
  row("", 0.0, "pairs evaluated / N", static_cast<double>(L.pairs_evaluated) / data.size());

  t = Timer();
  BoundsOptions bo;
  bo.threads = threads;
  const DataDrivenBounds bounds(data, Norm::Inf, L.L, bo);
  row("k-d tree build", t.seconds(), "", 0.0);

  std::vector<double> qs(Q * n), up(Q), lw(Q);
  for (auto& v : qs) v = u(rng);
  t = Timer();
  bounds.upper(qs.data(), Q, up.data());
  bounds.lower(qs.data(), Q, lw.data());
  const double tq = t.seconds();
  row("Prop. 1 queries (tree)", tq, "us per query (up+lo)", 1e6 * tq / Q);
  const std::size_t QB = std::min<std::size_t>(Q, 200);
  t = Timer();
  double mismatch = 0.0;
  for (std::size_t i = 0; i < QB; ++i)
    mismatch += (bounds.upperBruteForce(qs.data() + i * n) != up[i]) + (bounds.lowerBruteForce(qs.data() + i * n) != lw[i]);
  const double tb = t.seconds();
  row("Prop. 1 queries (brute)", tb, "us per query (up+lo)", 1e6 * tb / QB);
  row("", 0.0, "mismatches", mismatch);

  for (AbstractionMode mode : {AbstractionMode::Incremental, AbstractionMode::OneShot}) {
    t = Timer();
    PartitionOptions opt;
    opt.pieces.assign(n, m);
    opt.abstraction.resolution = r;
    opt.abstraction.mode = mode;
    opt.threads = threads;
    const PwaAbstraction pwa = abstractPartition(bounds, dataBox(data), opt, scaling, po.delta_q);
    const double ta = t.seconds();
    double tmax = 0.0, band = 0.0, smax = 0.0;
    std::size_t cnt = 0;
    for (const auto& reg : pwa.regions) {
      tmax = std::max(tmax, reg.theta);
      smax = std::max(smax, reg.sigma);
      band += reg.stats.band_mean * reg.stats.data_points;
      cnt += reg.stats.data_points;
    }
    const bool inc = mode == AbstractionMode::Incremental;
    row(inc ? "PWA, Alg. 2 incremental" : "PWA, one-shot LP", ta, "regions", static_cast<double>(pwa.regions.size()));
    row("", 0.0, "max theta", tmax);
    row("", 0.0, "max sigma", smax);
    row("", 0.0, "mean band at data", band / cnt);
    t = Timer();
    SoundnessOptions so;
    so.random_per_region = 100;
    const SoundnessReport rep = checkSoundness(pwa, bounds, so);
    row("soundness check", t.seconds(), "largest violation", rep.max_violation);
  }
  return 0;
}
