#include "abstraction/abstraction_builder.hpp"

#include <cmath>
#include <utility>

#include "abstraction/lipschitz_estimate.hpp"
#include "abstraction/partition.hpp"
#include "abstraction/preprocessing.hpp"
#include "core/error.hpp"
#include "core/stopwatch.hpp"

namespace discern::abstraction {
namespace {

/// The samples in scaled inputs with their scaled input noise (see the file comment of the
/// header); returns the scaled box noise in `eps_q_box` (0 for per-sample noise).
SampleSet scaledSamples(const SampleSet& raw, const InputScaling& scaling, const BuildOptions& o,
                        double& eps_q_box) {
  eps_q_box = 0.0;
  if (o.input_noise.empty()) return scaling.apply(raw);
  if (static_cast<int>(o.input_noise.size()) != raw.dim())
    throw core::InputError(o.source, 0, "input noise",
                           "expected " + std::to_string(raw.dim()) + " bounds, one per input, got " +
                               std::to_string(o.input_noise.size()));
  std::vector<double> d(o.input_noise.size());
  for (std::size_t k = 0; k < d.size(); ++k) d[k] = o.input_noise[k] / scaling.scale[k];
  eps_q_box = combine(o.norm, d.data(), static_cast<int>(d.size()));
  SampleSet scaled(raw.dim());
  scaled.input_names = raw.input_names;
  scaled.output_name = raw.output_name;
  scaled.reserve(raw.size());
  std::vector<double> q(static_cast<std::size_t>(raw.dim()));
  for (std::size_t j = 0; j < raw.size(); ++j) {
    scaling.toScaled(raw.q(j), q.data());
    scaled.add(q, raw.p(j), eps_q_box, raw.epsP(j));
  }
  return scaled;
}

}  // namespace

Abstraction buildBounds(const SampleSet& raw, const BuildOptions& o) {
  if (raw.empty()) throw core::InputError(o.source, 0, {}, "no samples");
  Abstraction a;
  core::Stopwatch watch;
  a.raw_points = raw.size();
  a.scaling = InputScaling::fromData(raw, o.scaling, o.scales);
  PreprocessOptions po;
  po.delta_q = o.delta_q;
  po.norm = o.norm;
  SampleSet merged = preprocess(scaledSamples(raw, a.scaling, o, a.eps_q_scaled), po).merged;
  merged.input_names = raw.input_names;
  merged.output_name = raw.output_name;
  a.merged_points = merged.size();
  a.seconds.preprocess = watch.seconds();

  watch.restart();
  a.lipschitz_estimated = !o.lipschitz.has_value();
  if (a.lipschitz_estimated) {
    LipschitzOptions lo;
    lo.norm = o.norm;
    lo.threads = o.threads;
    a.lipschitz_estimate = estimateLipschitz(merged, lo).upper_bound;
    if (!std::isfinite(a.lipschitz_estimate))
      throw core::InputError(o.source, 0, {},
                             "the Lipschitz estimate (3) is infinite: two samples share an input "
                             "but differ in output beyond their noise (raise delta_q or the noise "
                             "bounds)");
    a.lipschitz = o.lipschitz_factor * a.lipschitz_estimate;
  } else {
    a.lipschitz = *o.lipschitz;
  }
  a.seconds.lipschitz = watch.seconds();

  watch.restart();
  BoundsOptions bo;
  bo.threads = o.threads;
  a.bounds = std::make_shared<const DataDrivenBounds>(std::move(merged), o.norm, a.lipschitz, bo);
  a.seconds.bounds = watch.seconds();
  return a;
}

void buildPwa(Abstraction& a, const BuildOptions& o) {
  core::Stopwatch watch;
  PartitionOptions po;
  po.pieces = o.pieces;
  po.min_points = o.min_points;
  po.shrink_to_data = o.shrink_to_data;
  po.margin = o.margin;
  po.threads = o.threads;
  po.abstraction.resolution = o.resolution;
  po.abstraction.mode = o.mode;
  po.abstraction.error = o.error;
  po.abstraction.sigma_rule = o.sigma_rule;
  Box bound = dataBox(a.bounds->samples());
  for (int k = 0; k < bound.dim(); ++k) {
    bound.lo[k] -= o.bound_margin;
    bound.hi[k] += o.bound_margin;
  }
  a.pwa = abstractPartition(*a.bounds, bound, po, a.scaling, o.delta_q);
  a.seconds.partition = watch.seconds();

  watch.restart();
  a.soundness = checkSoundness(a.pwa, *a.bounds, o.soundness);
  a.seconds.soundness = watch.seconds();
}

Abstraction build(const SampleSet& raw, const BuildOptions& options) {
  Abstraction a = buildBounds(raw, options);
  buildPwa(a, options);
  return a;
}

}  // namespace discern::abstraction
