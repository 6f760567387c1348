// Abstraction benchmark: time and memory of each stage of abstraction/ as the data grow.
//
//   discern_abstraction_bench                       # one run, N = 1e5 in 4-D, 4 pieces per dim
//   discern_abstraction_bench -N 1000000 -n 4 -m 4  # 10^6 samples in 4-D, 256 regions
//   discern_abstraction_bench --sweep               # N = 1e3..1e6, n = 1, 2, 4, 6, m = 1, 2, 4
//   discern_abstraction_bench --shift-study         # sigma vs certified shift vs refinement, N = 1e5, 1e6, n = 2, 4, 6
//   discern_abstraction_bench --informativeness     # band vs f_D band of a smooth function, n = 1, 2, 4, 6
//
// Data: f(q) = sum_k sin(2 q_k + k) + uniform noise in [-0.01, 0.01] on [0, 1]^n, noise bounds
// eps_p = 0.01, eps_q = 0.001; pre-processing with delta_q = 0.01 (scaled inputs).
// A single run prints one row per stage (seconds, peak RSS, the stage's key number). The sweep
// prints one row per configuration; each configuration runs in a forked child, so the peak RSS
// column is that configuration's own.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <CLI/CLI.hpp>

#include "abstraction/input_scaling.hpp"
#include "abstraction/lipschitz_estimate.hpp"
#include "abstraction/partition.hpp"
#include "abstraction/preprocessing.hpp"
#include "abstraction/soundness_check.hpp"
#include "core/stopwatch.hpp"
#include "shift_study.hpp"

using namespace discern::abstraction;

namespace {

double peakMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

struct Config {
  std::size_t N = 100000;    ///< samples
  int n = 4;                 ///< input dimension
  int m = 4;                 ///< pieces per dimension (m^n regions)
  double resolution = 0.125; ///< grid resolution r of Alg. 2 (scaled inputs)
  std::size_t queries = 100000;
  int threads = 0;           ///< 0: all cores
  std::size_t brute_queries = 200;
  int soundness_random = 100;  ///< random points per region in the soundness check
};

/// Everything one configuration measures.
struct Measurement {
  std::size_t points_after = 0;
  double t_pre = 0, t_lip = 0, t_tree = 0, us_tree = 0, us_brute = 0;
  double L = 0, pairs_per_point = 0;
  int mismatches = 0;
  std::size_t regions = 0;
  double t_inc = 0, theta_inc = 0, band_inc = 0, t_one = 0, theta_one = 0, band_one = 0;
  double sigma = 0, violation = -1e300, t_sound = 0;
};

SampleSet syntheticSamples(const Config& c, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet raw(c.n);
  raw.reserve(c.N);
  std::vector<double> q(c.n);
  for (std::size_t j = 0; j < c.N; ++j) {
    double f = 0.0;
    for (int k = 0; k < c.n; ++k) {
      q[k] = u(rng);
      f += std::sin(2.0 * q[k] + k);
    }
    raw.add(q, f + 0.01 * (2.0 * u(rng) - 1.0), 0.001, 0.01);
  }
  return raw;
}

/// Runs every stage once; `row` (may be null) is called after each stage with its time.
template <class Row>
Measurement measure(const Config& c, Row&& row) {
  Measurement r;
  std::mt19937_64 rng(1);
  const SampleSet raw = syntheticSamples(c, rng);
  discern::core::Stopwatch t;
  const InputScaling scaling = InputScaling::fromData(raw, ScalingMode::DataRange);
  const SampleSet scaled = scaling.apply(raw);
  row("scaling", t.seconds(), "points", static_cast<double>(scaled.size()));

  t.restart();
  PreprocessOptions po;
  po.delta_q = 0.01;
  const SampleSet data = preprocess(scaled, po).merged;
  r.t_pre = t.seconds();
  r.points_after = data.size();
  row("pre-processing (Alg. 1)", r.t_pre, "points after", static_cast<double>(data.size()));

  t.restart();
  LipschitzOptions lo;
  lo.threads = c.threads;
  const LipschitzResult L = estimateLipschitz(data, lo);
  r.t_lip = t.seconds();
  r.L = L.L;
  r.pairs_per_point = static_cast<double>(L.pairs_evaluated) / data.size();
  row("Lipschitz (3), exact", r.t_lip, "L (inf-norm)", L.L);
  row("", 0.0, "pairs evaluated / N", r.pairs_per_point);

  t.restart();
  BoundsOptions bo;
  bo.threads = c.threads;
  const DataDrivenBounds bounds(data, Norm::Inf, L.L, bo);
  r.t_tree = t.seconds();
  row("k-d tree build", r.t_tree, "", 0.0);

  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> qs(c.queries * c.n), up(c.queries), lw(c.queries);
  for (auto& v : qs) v = u(rng);
  t.restart();
  bounds.upper(qs.data(), c.queries, up.data());
  bounds.lower(qs.data(), c.queries, lw.data());
  const double tq = t.seconds();
  r.us_tree = 1e6 * tq / std::max<std::size_t>(1, c.queries);
  row("Prop. 1 queries (tree)", tq, "us per query (up+lo)", r.us_tree);
  const std::size_t qb = std::min(c.queries, c.brute_queries);
  t.restart();
  for (std::size_t i = 0; i < qb; ++i)
    r.mismatches += (bounds.upperBruteForce(qs.data() + i * c.n) != up[i]) +
                    (bounds.lowerBruteForce(qs.data() + i * c.n) != lw[i]);
  const double tb = t.seconds();
  r.us_brute = 1e6 * tb / std::max<std::size_t>(1, qb);
  row("Prop. 1 queries (brute)", tb, "us per query (up+lo)", r.us_brute);
  row("", 0.0, "mismatches", r.mismatches);

  for (AbstractionMode mode : {AbstractionMode::Incremental, AbstractionMode::OneShot}) {
    t.restart();
    PartitionOptions opt;
    opt.pieces.assign(c.n, c.m);
    opt.abstraction.resolution = c.resolution;
    opt.abstraction.mode = mode;
    opt.threads = c.threads;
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
    (inc ? r.t_inc : r.t_one) = ta;
    (inc ? r.theta_inc : r.theta_one) = tmax;
    (inc ? r.band_inc : r.band_one) = band / std::max<std::size_t>(1, cnt);
    r.regions = pwa.regions.size();
    r.sigma = smax;
    row(inc ? "PWA, Alg. 2 incremental" : "PWA, one-shot LP", ta, "regions",
        static_cast<double>(pwa.regions.size()));
    row("", 0.0, "max theta", tmax);
    row("", 0.0, "max sigma", smax);
    row("", 0.0, "mean band at data", band / std::max<std::size_t>(1, cnt));
    t.restart();
    SoundnessOptions so;
    so.random_per_region = c.soundness_random;
    const SoundnessReport rep = checkSoundness(pwa, bounds, so);
    r.t_sound += t.seconds();
    r.violation = std::max(r.violation, rep.max_violation);
    row("soundness check", t.seconds(), "largest violation", rep.max_violation);
  }
  return r;
}

void singleRun(const Config& c) {
  std::printf("N = %zu, n = %d, pieces = %d^n, r = %g, queries = %zu, threads = %d\n", c.N, c.n,
              c.m, c.resolution, c.queries, c.threads);
  std::printf("| %-28s | %9s | %8s | %-26s | %14s |\n", "stage", "seconds", "peak MB", "result", "value");
  std::printf("|------------------------------|-----------|----------|----------------------------|----------------|\n");
  measure(c, [](const char* stage, double s, const char* what, double value) {
    std::printf("| %-28s | %9.3f | %8.1f | %-26s | %14.6g |\n", stage, s, peakMb(), what, value);
    std::fflush(stdout);
  });
}

/// One configuration in a forked child: its row, with that child's own peak RSS.
void sweepRow(const Config& c) {
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    const Measurement r = measure(c, [](const char*, double, const char*, double) {});
    std::printf("| %7zu | %d | %4zu | %7zu | %6.2f | %7.2f | %6.1f | %5.2f | %7.1f | %7.0f | %d | %6.2f | %6.3f | %6.2f | %6.3f | %9.2e | %7.1f |\n",
                c.N, c.n, r.regions, r.points_after, r.t_pre, r.t_lip, r.pairs_per_point, r.t_tree,
                r.us_tree, r.us_brute, r.mismatches, r.t_inc, r.theta_inc, r.t_one, r.theta_one,
                r.violation, peakMb());
    std::fflush(stdout);
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    std::printf("| %7zu | %d | failed (status %d) |\n", c.N, c.n, status);
}

void sweep(Config base, const std::vector<std::size_t>& sizes, const std::vector<int>& dims,
           const std::vector<int>& pieces) {
  std::printf("Sweep: f = sum_k sin(2 q_k + k) on [0,1]^n, r = %g, %zu queries, threads = %d; "
              "times in seconds, query times in us (upper + lower bound)\n",
              base.resolution, base.queries, base.threads);
  std::printf("| N       | n | regs | after   | Alg. 1 | L exact | pairs/N | tree  | us/q tree | us/q brute | ≠ | Alg. 2 | theta  | 1-shot | theta  | violation | peak MB |\n");
  std::printf("|---------|---|------|---------|--------|---------|--------|-------|---------|---------|---|--------|--------|--------|--------|-----------|---------|\n");
  for (int n : dims)
    for (std::size_t N : sizes)
      for (int m : pieces) {
        Config c = base;
        c.N = N;
        c.n = n;
        c.m = m;
        // Keep the grid of Alg. 2 affordable in high dimension: at most 4 intervals per side of
        // a region (the number of grid points grows as (intervals + 1)^n).
        c.resolution = std::max(base.resolution, 1.0 / (4.0 * m));
        if (n >= 6) c.resolution = std::max(c.resolution, 1.0 / (2.0 * m));
        sweepRow(c);
      }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"discern_abstraction_bench: time and memory of pre-processing, the Lipschitz "
               "estimate, the Prop. 1 index and the piecewise-affine reduction"};
  Config c;
  bool do_sweep = false;
  std::vector<std::size_t> sizes{1000, 10000, 100000, 1000000};
  std::vector<int> dims{1, 2, 4, 6};
  std::vector<int> pieces{1, 2, 4};
  app.add_option("-N,--samples", c.N, "Number of samples")->check(CLI::PositiveNumber);
  app.add_option("-n,--dim", c.n, "Input dimension")->check(CLI::Range(1, 12));
  app.add_option("-m,--pieces", c.m, "Pieces per dimension (m^n regions)")->check(CLI::Range(1, 16));
  app.add_option("-r,--resolution", c.resolution, "Grid resolution of Alg. 2 (scaled inputs)")
      ->check(CLI::PositiveNumber);
  app.add_option("-q,--queries", c.queries, "Prop. 1 bound queries")->check(CLI::NonNegativeNumber);
  app.add_option("-t,--threads", c.threads, "Threads (0: all cores)")->check(CLI::NonNegativeNumber);
  app.add_flag("--sweep", do_sweep, "One row per (N, n, m) of --sizes x --dims x --pieces-list");
  app.add_option("--sizes", sizes, "Sweep: sample counts")->delimiter(',');
  app.add_option("--dims", dims, "Sweep: input dimensions")->delimiter(',');
  app.add_option("--pieces-list", pieces, "Sweep: pieces per dimension")->delimiter(',');
  bool shift_study = false, informativeness = false;
  discern::bench::ShiftStudyConfig sc;
  discern::bench::InformativenessConfig ic;
  app.add_flag("--shift-study", shift_study,
               "Step 5 of Alg. 2 with sigma, with the certified shift, and the refinement: time, memory, band");
  app.add_option("--shift-sizes", sc.sizes, "Shift study: sample counts")->delimiter(',');
  app.add_option("--shift-dims", sc.dims, "Shift study: input dimensions")->delimiter(',');
  app.add_flag("--informativeness", informativeness,
               "Band against the f_D band of a smooth function refined up to --max-regions, per dimension");
  app.add_option("--info-dims", ic.dims, "Informativeness: input dimensions")->delimiter(',');
  app.add_option("--info-sizes", ic.sizes, "Informativeness: sample counts")->delimiter(',');
  app.add_option("--max-regions", ic.max_regions, "Informativeness: the refinement's budget")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  sc.threads = ic.threads = c.threads;
  if (shift_study) discern::bench::shiftStudy(sc);
  else if (informativeness) discern::bench::informativenessStudy(ic);
  else if (do_sweep) sweep(c, sizes, dims, pieces);
  else singleRun(c);
  return 0;
}
