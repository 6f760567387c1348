#include "apps/intent/intent_abstraction.hpp"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "abstraction/abstraction_builder.hpp"
#include "core/error.hpp"
#include "core/stopwatch.hpp"

namespace discern::apps::intent {
namespace {

/// The builder's options of the abstraction stage: data-range scaling, the noise box `input_noise`
/// (raw units) for every sample, regions hugging the data with `margin`, the partitioned box
/// widened by the same margin.
abstraction::BuildOptions buildOptions(const AbstractionStageOptions& o, const std::string& name,
                                       std::vector<double> input_noise = {}) {
  abstraction::BuildOptions b;
  b.scaling = abstraction::ScalingMode::DataRange;
  b.input_noise = std::move(input_noise);
  b.norm = o.norm;
  b.delta_q = o.delta_q;
  b.lipschitz_factor = o.lipschitz_factor;
  b.min_points = 1;
  b.shrink_to_data = true;
  b.margin = o.margin;
  b.bound_margin = o.margin;
  b.resolution = o.resolution;
  b.shift = o.shift;
  b.local_lipschitz = o.local_lipschitz;
  if (o.refine) {
    b.max_regions = o.max_regions;
    b.band_ratio = o.band_ratio;
    b.data_margin = o.data_margin;
  }
  b.threads = o.threads;
  b.source = "intent: " + name;
  return b;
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
  const core::Stopwatch watch;
  FunctionModel f;
  f.data = abstraction::buildBounds(raw, buildOptions(o, name, input_noise));
  f.name = std::move(name);
  f.state_of_input = std::move(state_of_input);
  f.raw = raw;
  for (double e : f.data.bounds->samples().epsQ()) f.margin_data = std::max(f.margin_data, e);
  f.margin_used = std::max(o.margin, f.margin_data);
  f.seconds_data = watch.seconds();
  return f;
}

void widenBands(FunctionModel& f, double width) {
  if (width <= 0) return;
  for (abstraction::Informativeness& info : f.info)
    for (abstraction::BandComparison* c : {&info.at_points, &info.in_box}) {
      c->band.mean += 2 * width;
      c->band.max += 2 * width;
      if (c->fd_band.mean > 0) c->ratio = c->band.mean / c->fd_band.mean;
    }
  for (std::size_t n = 0; n < f.pwa.size(); ++n) {
    for (abstraction::PwaRegion& r : f.pwa[n].regions) {
      r.planes.F_lo -= width;
      r.planes.F_up += width;
      r.theta += 2 * width;
    }
    f.band_mean[n] += 2 * width;
    f.band_max[n] += 2 * width;
  }
}

AbstractionStageOptions paperVariant(const AbstractionStageOptions& options) {
  AbstractionStageOptions o = options;
  o.shift = abstraction::ShiftRule::Proposition2;
  o.refine = false;
  o.local_lipschitz = false;
  return o;
}

namespace {

/// Records a built abstraction in f: the bands at the raw training points, the informativeness.
void record(FunctionModel& f, abstraction::Abstraction& a, double seconds) {
  double sum = 0.0, mx = 0.0;
  std::size_t inside = 0, outside = 0;
  for (std::size_t j = 0; j < f.raw.size(); ++j) {
    double lo = 0, up = 0;
    if (!a.pwa.evaluateRaw(f.raw.q(j), lo, up)) {
      ++outside;
      continue;
    }
    sum += up - lo;
    mx = std::max(mx, up - lo);
    ++inside;
  }
  std::vector<double> pts(f.raw.size() * static_cast<std::size_t>(f.raw.dim()));
  for (std::size_t j = 0; j < f.raw.size(); ++j) a.scaling.toScaled(f.raw.q(j), pts.data() + j * f.raw.dim());
  f.info.push_back(abstraction::assessInformativeness(a.pwa, *a.bounds, pts.data(), f.raw.size()));
  f.band_mean.push_back(inside ? sum / static_cast<double>(inside) : 0.0);
  f.band_max.push_back(mx);
  f.outside.push_back(outside);
  f.pwa.push_back(std::move(a.pwa));
  f.soundness.push_back(a.soundness);
  f.seconds_pwa.push_back(seconds);
}

}  // namespace

void addPwa(FunctionModel& f, int regions, const AbstractionStageOptions& options, bool paper) {
  const core::Stopwatch watch;
  const AbstractionStageOptions o = paper ? paperVariant(options) : options;
  abstraction::BuildOptions b = buildOptions(o, f.name);
  b.margin = b.bound_margin = f.margin_used;
  b.pieces = piecesFor(f.state_of_input, o.split_states, regions);
  abstraction::Abstraction a = f.data;  // the data side is shared (the bounds by pointer)
  abstraction::buildPwa(a, b);
  record(f, a, watch.seconds());
}

void addPwaJoint(FunctionModel& fx, FunctionModel& fy, int regions, const AbstractionStageOptions& options) {
  if (!options.refine) {
    addPwa(fx, regions, options);
    addPwa(fy, regions, options);
    return;
  }
  const core::Stopwatch watch;
  abstraction::BuildOptions b = buildOptions(options, fmt::format("{}/{}", fx.name, fy.name));
  b.pieces = piecesFor(fx.state_of_input, options.split_states, regions);
  abstraction::Abstraction ax = fx.data, ay = fy.data;
  abstraction::buildPwaJoint({&ax, &ay}, b);
  const double seconds = 0.5 * watch.seconds();
  record(fx, ax, seconds);
  record(fy, ay, seconds);
}

}  // namespace discern::apps::intent
