#include "shift_study.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "abstraction/abstraction_builder.hpp"
#include "abstraction/informativeness.hpp"
#include "abstraction/partition.hpp"
#include "abstraction/preprocessing.hpp"
#include "abstraction/refinement.hpp"
#include "core/stopwatch.hpp"

namespace discern::bench {
namespace {

using namespace discern::abstraction;

double peakMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

/// Runs `body` in a forked child so that its peak RSS is its own; waits for it.
template <class Body>
void forked(Body body) {
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    body();
    std::fflush(stdout);
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::printf("| failed (status %d) |\n", status);
}

/// The sweep's data: f = sum_k sin(2 q_k + k) on [0, 1]^n with uniform noise in [-0.01, 0.01],
/// eps_p = 0.01, eps_q = 0.001, merged with delta_q = 0.01. L = 2n bounds the inf-norm
/// Lipschitz constant (|df/dq_k| <= 2), so no estimate is needed.
DataDrivenBounds sweepBounds(std::size_t N, int n, int threads) {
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
  PreprocessOptions po;
  po.delta_q = 0.01;
  BoundsOptions bo;
  bo.threads = threads;
  return DataDrivenBounds(preprocess(raw, po).merged, Norm::Inf, 2.0 * n, bo);
}

struct StageResult {
  double seconds = 0.0, peak_mb = 0.0, theta = 0.0, band = 0.0, shift = 0.0;
  std::size_t regions = 0;
};

/// The largest theta and shift, and the mean band at the samples, of an abstraction.
StageResult summarize(const PwaAbstraction& pwa) {
  StageResult r;
  std::size_t points = 0;
  for (const PwaRegion& reg : pwa.regions) {
    r.theta = std::max(r.theta, reg.theta);
    r.shift = std::max({r.shift, reg.shift_up, reg.shift_lo});
    r.band += reg.stats.band_mean * static_cast<double>(reg.stats.data_points);
    points += reg.stats.data_points;
  }
  r.band /= static_cast<double>(std::max<std::size_t>(points, 1));
  r.regions = pwa.regions.size();
  return r;
}

void shiftRow(const ShiftStudyConfig& c, std::size_t N, int n) {
  forked([&] {
    const DataDrivenBounds bounds = sweepBounds(N, n, c.threads);
    const double base_mb = peakMb();
    const Box box = dataBox(bounds.samples());
    const InputScaling scaling = InputScaling::identity(n);
    StageResult res[3];
    for (int variant = 0; variant < 3; ++variant) {
      AbstractionOptions ao;
      ao.resolution = c.resolution;
      ao.shift = variant == 0 ? ShiftRule::Proposition2 : ShiftRule::Certified;
      const core::Stopwatch watch;
      PwaAbstraction pwa;
      if (variant < 2) {
        PartitionOptions po;
        po.pieces.assign(n, c.pieces);
        po.margin = 0.0;
        po.threads = c.threads;
        po.abstraction = ao;
        pwa = abstractPartition(bounds, box, po, scaling);
      } else {
        RefinementOptions ro;
        ro.max_regions = static_cast<int>(std::lround(std::pow(c.pieces, n)));
        ro.band_ratio = 0.0;  // refine up to the budget
        ro.margin = 0.01;
        ro.threads = c.threads;
        ro.abstraction = ao;
        ro.abstraction.min_intervals = 2;
        pwa = refinePartition(bounds, box, ro, scaling);
      }
      res[variant] = summarize(pwa);
      res[variant].seconds = watch.seconds();
      res[variant].peak_mb = peakMb() - base_mb;
    }
    std::printf("| %7zu | %d | %7zu | %4zu | %7.3f %6.1f %6.3f %6.3f | %7.3f %6.1f %6.3f %6.3f | %4zu | %7.3f %6.1f "
                "%6.3f %6.3f |\n",
                N, n, bounds.samples().size(), res[0].regions, res[0].seconds, res[0].peak_mb, res[0].shift,
                res[0].band, res[1].seconds, res[1].peak_mb, res[1].shift, res[1].band, res[2].regions,
                res[2].seconds, res[2].peak_mb, res[2].shift, res[2].band);
  });
}

/// The smooth function of the 2-D study, extended: tanh(2 a) cos(1.5 b) + 0.3 a b +
/// sum_{k >= 2} 0.3 sin(2 q_k) on [-1, 1]^n (b = 0 for n = 1).
double smooth(const double* q, int n) {
  const double a = q[0], b = n > 1 ? q[1] : 0.0;
  double f = std::tanh(2.0 * a) * std::cos(1.5 * b) + 0.3 * a * b;
  for (int k = 2; k < n; ++k) f += 0.3 * std::sin(2.0 * q[k]);
  return f;
}

void informativenessRow(const InformativenessConfig& c, int n, std::size_t N) {
  forked([&] {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    SampleSet raw(n);
    std::vector<double> q(n);
    for (std::size_t j = 0; j < N; ++j) {
      for (int k = 0; k < n; ++k) q[k] = u(rng);
      raw.add(q, smooth(q.data(), n));
    }
    std::vector<double> pts(raw.size() * n);
    for (int variant = 0; variant < 2; ++variant) {
      BuildOptions o;
      o.shift = ShiftRule::Certified;
      o.max_regions = variant == 0 ? 1 : c.max_regions;
      o.threads = c.threads;
      const core::Stopwatch watch;
      const Abstraction a = build(raw, o);
      const double seconds = watch.seconds();
      for (std::size_t j = 0; j < raw.size(); ++j) a.scaling.toScaled(raw.q(j), pts.data() + j * n);
      InformativenessOptions io;
      io.box_points = c.box_points;
      const Informativeness info = assessInformativeness(a.pwa, *a.bounds, pts.data(), raw.size(), io);
      std::printf("| %d | %5zu | %3zu | %8.4f | %8.4f | %6.2f | %5.1f %% | %9.2e | %7.2f |\n", n, N, info.regions,
                  info.in_box.band.mean, info.in_box.fd_band.mean, info.in_box.ratio, 100.0 * info.coverage,
                  a.soundness.max_violation, seconds);
    }
  });
}

}  // namespace

void shiftStudy(const ShiftStudyConfig& c) {
  std::printf("Shift study: f = sum_k sin(2 q_k + k) + noise on [0,1]^n, L = 2n, delta_q = 0.01, r = %g, %d pieces "
              "per input (the refinement's budget is the same region count); per variant seconds, peak MB above the "
              "data side, largest shift, mean band at the data\n",
              c.resolution, c.pieces);
  std::printf("| N       | n | merged  | regs | Alg. 2 + sigma (s, MB, shift, band) | Alg. 2 + certified shift            | "
              "regs | refinement + certified shift        |\n");
  std::printf("|---------|---|---------|------|-------------------------------------|-------------------------------------|"
              "------|-------------------------------------|\n");
  for (int n : c.dims)
    for (std::size_t N : c.sizes) shiftRow(c, N, n);
}

void informativenessStudy(const InformativenessConfig& c) {
  std::printf("Informativeness: tanh(2a) cos(1.5b) + 0.3ab + sum_{k>=2} 0.3 sin(2 q_k) on [-1,1]^n, N uniform "
              "noise-free samples, L by eq. (3), certified shift; one region, then refined up to %d; %zu uniform "
              "points of the data box\n",
              c.max_regions, c.box_points);
  std::printf("| n | N     | regions | band (box) | f_D band | ratio | covered | violation | seconds |\n");
  std::printf("|---|-------|---------|------------|----------|-------|---------|-----------|---------|\n");
  for (int n : c.dims)
    for (std::size_t N : c.sizes) informativenessRow(c, n, N);
}

}  // namespace discern::bench
