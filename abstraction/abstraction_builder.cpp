#include "abstraction/abstraction_builder.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "abstraction/lipschitz_estimate.hpp"
#include "abstraction/partition.hpp"
#include "abstraction/preprocessing.hpp"
#include "abstraction/refinement.hpp"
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
  const SampleSet scaled = scaledSamples(raw, a.scaling, o, a.eps_q_scaled);
  for (std::size_t j = 0; j < scaled.size(); ++j) a.eps_q_max = std::max(a.eps_q_max, scaled.epsQ(j));
  a.delta_q = o.delta_q;
  SampleSet merged = preprocess(scaled, po).merged;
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

namespace {

/// Alg. 2's options of every region.
AbstractionOptions regionOptions(const BuildOptions& o) {
  AbstractionOptions ao;
  ao.resolution = o.resolution;
  ao.min_intervals = o.min_intervals;
  ao.mode = o.mode;
  ao.error = o.error;
  ao.sigma_rule = o.sigma_rule;
  ao.shift = o.shift;
  ao.shift_options = o.shift_options;
  ao.local_lipschitz = o.local_lipschitz;
  ao.local.factor = o.lipschitz ? 1.0 : o.lipschitz_factor;
  return ao;
}

/// The refinement's options; the margin from the data of `abstractions` unless given.
RefinementOptions refinementOptions(const BuildOptions& o, const std::vector<Abstraction*>& abstractions) {
  RefinementOptions ro;
  ro.pieces = o.pieces;
  ro.max_regions = o.max_regions;
  ro.band_ratio = o.band_ratio;
  ro.margin = o.data_margin;
  if (ro.margin < 0.0) {
    ro.margin = 0.0;
    for (const Abstraction* a : abstractions) ro.margin = std::max(ro.margin, a->delta_q + a->eps_q_max);
  }
  ro.min_points = o.min_split_points;
  ro.threads = o.threads;
  ro.abstraction = regionOptions(o);
  // Refined regions get small: Lemma 1 still sees an interior grid point per input.
  ro.abstraction.min_intervals = std::max(2, o.min_intervals);
  return ro;
}

/// The box of every abstraction's merged samples, widened by `margin`.
Box refinementBound(const std::vector<Abstraction*>& abstractions, double margin) {
  Box bound = dataBox(abstractions.front()->bounds->samples());
  for (const Abstraction* a : abstractions) {
    const Box b = dataBox(a->bounds->samples());
    for (int k = 0; k < bound.dim(); ++k) {
      bound.lo[k] = std::min(bound.lo[k], b.lo[k]);
      bound.hi[k] = std::max(bound.hi[k], b.hi[k]);
    }
  }
  for (int k = 0; k < bound.dim(); ++k) {
    bound.lo[k] -= margin;
    bound.hi[k] += margin;
  }
  return bound;
}

}  // namespace

void buildPwaJoint(const std::vector<Abstraction*>& abstractions, const BuildOptions& o) {
  if (abstractions.empty() || o.max_regions < 1)
    throw core::InputError(o.source, 0, "max regions", "a joint partition needs abstractions and a budget >= 1");
  const core::Stopwatch watch;
  std::vector<const DataDrivenBounds*> bounds;
  std::vector<InputScaling> scaling;
  for (const Abstraction* a : abstractions) {
    if (a->bounds->dim() != abstractions.front()->bounds->dim() ||
        a->scaling.offset != abstractions.front()->scaling.offset ||
        a->scaling.scale != abstractions.front()->scaling.scale)
      throw core::InputError(o.source, 0, "inputs", "a joint partition needs the same inputs and scaling");
    bounds.push_back(a->bounds.get());
    scaling.push_back(a->scaling);
  }
  const RefinementOptions ro = refinementOptions(o, abstractions);
  std::vector<PwaAbstraction> pwa =
      refinePartitionJoint(bounds, refinementBound(abstractions, ro.margin), ro, scaling, o.delta_q);
  const double seconds = watch.seconds() / static_cast<double>(abstractions.size());
  for (std::size_t f = 0; f < abstractions.size(); ++f) {
    Abstraction& a = *abstractions[f];
    a.pwa = std::move(pwa[f]);
    a.seconds.partition = seconds;
    const core::Stopwatch check;
    a.soundness = checkSoundness(a.pwa, *a.bounds, o.soundness);
    a.seconds.soundness = check.seconds();
  }
}

void buildPwa(Abstraction& a, const BuildOptions& o) {
  core::Stopwatch watch;
  const Box data = dataBox(a.bounds->samples());
  if (o.max_regions > 0) {
    const RefinementOptions ro = refinementOptions(o, {&a});
    a.pwa = refinePartition(*a.bounds, refinementBound({&a}, ro.margin), ro, a.scaling, o.delta_q);
  } else {
    PartitionOptions po;
    po.pieces = o.pieces;
    po.min_points = o.min_points;
    po.shrink_to_data = o.shrink_to_data;
    po.margin = o.margin;
    po.threads = o.threads;
    po.abstraction = regionOptions(o);
    Box bound = data;
    for (int k = 0; k < bound.dim(); ++k) {
      bound.lo[k] -= o.bound_margin;
      bound.hi[k] += o.bound_margin;
    }
    a.pwa = abstractPartition(*a.bounds, bound, po, a.scaling, o.delta_q);
  }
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
