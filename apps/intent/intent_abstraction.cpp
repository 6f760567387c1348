#include "apps/intent/intent_abstraction.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "abstraction/lipschitz_estimate.hpp"
#include "abstraction/partition.hpp"
#include "abstraction/preprocessing.hpp"
#include "core/error.hpp"

namespace discern::apps::intent {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// ||(n_k / scale_k)_k|| in the norm: the scaled noise of a raw noise box.
double scaledNoise(const std::vector<double>& noise, const abstraction::InputScaling& s, abstraction::Norm norm) {
  std::vector<double> d(noise.size());
  for (std::size_t k = 0; k < noise.size(); ++k) d[k] = noise[k] / s.scale[k];
  return abstraction::combine(norm, d.data(), static_cast<int>(d.size()));
}

}  // namespace

std::vector<int> piecesFor(const std::vector<int>& state_of_input, const std::vector<int>& split_states, int regions) {
  std::vector<int> pieces(state_of_input.size(), 1);
  for (std::size_t k = 0; k < state_of_input.size(); ++k)
    if (std::find(split_states.begin(), split_states.end(), state_of_input[k]) != split_states.end())
      pieces[k] = regions;
  return pieces;
}

FunctionModel buildFunctionData(std::string name, std::vector<int> state_of_input, const abstraction::SampleSet& raw,
                                const std::vector<double>& input_noise, const AbstractionStageOptions& o) {
  if (raw.empty()) throw core::InputError("intent: no training samples for " + name);
  const auto t0 = Clock::now();
  FunctionModel f;
  f.name = std::move(name);
  f.state_of_input = std::move(state_of_input);
  f.raw = raw;
  f.scaling = abstraction::InputScaling::fromData(raw, abstraction::ScalingMode::DataRange);
  f.eps_q_scaled = scaledNoise(input_noise, f.scaling, o.norm);
  // Scaled samples with the exact scaled input noise.
  abstraction::SampleSet scaled(raw.dim());
  scaled.reserve(raw.size());
  std::vector<double> q(static_cast<std::size_t>(raw.dim()));
  for (std::size_t j = 0; j < raw.size(); ++j) {
    f.scaling.toScaled(raw.q(j), q.data());
    scaled.add(q, raw.p(j), f.eps_q_scaled, raw.epsP(j));
  }
  abstraction::PreprocessOptions po;
  po.delta_q = o.delta_q;
  po.norm = o.norm;
  abstraction::SampleSet merged = abstraction::preprocess(scaled, po).merged;
  merged.input_names = raw.input_names;
  merged.output_name = raw.output_name;
  f.merged_points = merged.size();
  abstraction::LipschitzOptions lo;
  lo.norm = o.norm;
  lo.threads = o.threads;
  f.lipschitz_estimate = abstraction::estimateLipschitz(merged, lo).upper_bound;
  if (!std::isfinite(f.lipschitz_estimate))
    throw core::InputError("intent: the Lipschitz estimate of " + f.name +
                           " is infinite (samples with equal inputs and different outputs: raise --delta-q)");
  f.lipschitz = o.lipschitz_factor * f.lipschitz_estimate;
  abstraction::BoundsOptions bo;
  bo.threads = o.threads;
  f.bounds = std::make_shared<abstraction::DataDrivenBounds>(std::move(merged), o.norm, f.lipschitz, bo);
  f.seconds_data = since(t0);
  return f;
}

void addPwa(FunctionModel& f, int regions, const AbstractionStageOptions& o) {
  const auto t0 = Clock::now();
  abstraction::PartitionOptions po;
  po.pieces = piecesFor(f.state_of_input, o.split_states, regions);
  po.min_points = 1;
  po.shrink_to_data = true;
  po.margin = o.margin;
  po.threads = o.threads;
  po.abstraction.resolution = o.resolution;
  abstraction::Box bound = abstraction::dataBox(f.bounds->samples());
  for (int k = 0; k < bound.dim(); ++k) {
    bound.lo[k] -= o.margin;
    bound.hi[k] += o.margin;
  }
  abstraction::PwaAbstraction pwa = abstraction::abstractPartition(*f.bounds, bound, po, f.scaling, o.delta_q);
  abstraction::SoundnessReport rep = abstraction::checkSoundness(pwa, *f.bounds);
  // Band width at the raw training points (output units).
  double sum = 0.0, mx = 0.0;
  std::size_t inside = 0, outside = 0;
  for (std::size_t j = 0; j < f.raw.size(); ++j) {
    double lo = 0, up = 0;
    if (!pwa.evaluateRaw(f.raw.q(j), lo, up)) {
      ++outside;
      continue;
    }
    sum += up - lo;
    mx = std::max(mx, up - lo);
    ++inside;
  }
  f.band_mean.push_back(inside ? sum / static_cast<double>(inside) : 0.0);
  f.band_max.push_back(mx);
  f.outside.push_back(outside);
  f.pwa.push_back(std::move(pwa));
  f.soundness.push_back(rep);
  f.seconds_pwa.push_back(since(t0));
}

}  // namespace discern::apps::intent
