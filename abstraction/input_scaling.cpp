#include "abstraction/input_scaling.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace discern::abstraction {

InputScaling InputScaling::identity(int n) {
  InputScaling s;
  s.mode = ScalingMode::Raw;
  s.offset.assign(n, 0.0);
  s.scale.assign(n, 1.0);
  return s;
}

InputScaling InputScaling::fromData(const SampleSet& raw, ScalingMode mode,
                                    const std::vector<double>& user_scales) {
  const int n = raw.dim();
  InputScaling s = identity(n);
  s.mode = mode;
  if (mode == ScalingMode::DataRange) {
    std::vector<double> lo, hi;
    raw.inputRange(lo, hi);
    for (int k = 0; k < n; ++k) {
      s.offset[k] = lo[k];
      const double w = hi[k] - lo[k];
      s.scale[k] = w > 0.0 ? w : 1.0;
    }
  } else if (mode == ScalingMode::User) {
    if (static_cast<int>(user_scales.size()) != n)
      throw core::InputError({}, 0, "scales",
                             "expected " + std::to_string(n) + " scales, got " +
                                 std::to_string(user_scales.size()));
    for (int k = 0; k < n; ++k) {
      if (!std::isfinite(user_scales[k]) || user_scales[k] <= 0.0)
        throw core::InputError({}, 0, "scales", "scale " + std::to_string(k) + " must be finite and > 0");
      s.scale[k] = user_scales[k];
    }
  }
  return s;
}

void InputScaling::toScaled(const double* raw, double* scaled) const {
  for (int k = 0; k < dim(); ++k) scaled[k] = (raw[k] - offset[k]) / scale[k];
}

void InputScaling::toRaw(const double* scaled, double* raw) const {
  for (int k = 0; k < dim(); ++k) raw[k] = scaled[k] * scale[k] + offset[k];
}

double InputScaling::epsQFactor() const {
  if (scale.empty()) return 1.0;
  return 1.0 / *std::min_element(scale.begin(), scale.end());
}

SampleSet InputScaling::apply(const SampleSet& raw) const {
  if (raw.dim() != dim()) throw core::InputError("scaling dimension does not match the samples");
  SampleSet out(raw.dim());
  out.input_names = raw.input_names;
  out.output_name = raw.output_name;
  out.reserve(raw.size());
  const double f = epsQFactor();
  std::vector<double> q(raw.dim());
  for (std::size_t j = 0; j < raw.size(); ++j) {
    toScaled(raw.q(j), q.data());
    // Rounding of the scaled coordinates is far below any meaningful eps_q; eps_q = 0 stays 0.
    out.add(q, raw.p(j), raw.epsQ(j) * f, raw.epsP(j));
  }
  return out;
}

}  // namespace discern::abstraction
