#pragma once
/// \file input_scaling.hpp
/// Scaled inputs: distances in (2), (3), (16) and the grid of Alg. 2 are taken in
///     s_k = (q_k - offset_k) / scale_k.
/// Default: offset = data minimum, scale = width of the data range (a zero width gives scale 1),
/// so every input spans [0, 1]; `Raw` keeps the units (offset 0, scale 1); `User` takes given
/// scales (offset 0). The scales are stored with the abstraction so that it can be evaluated
/// on raw inputs.
///
/// Noise bounds: a raw input noise ||dq||_i <= e becomes ||D^-1 dq||_i <= e / min_k scale_k in
/// scaled units (D = diag(scale)), so eps_q is divided by the smallest scale (conservative).
#include <vector>

#include "abstraction/sample_set.hpp"

namespace discern::abstraction {

enum class ScalingMode { DataRange, Raw, User };

struct InputScaling {
  ScalingMode mode = ScalingMode::Raw;
  std::vector<double> offset;  ///< per input
  std::vector<double> scale;   ///< per input, > 0

  /// The scaling of `mode` for these data; `user_scales` (one per input, > 0) for User.
  /// Throws core::InputError on a bad user scale.
  static InputScaling fromData(const SampleSet& raw, ScalingMode mode,
                               const std::vector<double>& user_scales = {});
  /// Identity scaling of dimension n.
  static InputScaling identity(int n);

  int dim() const { return static_cast<int>(scale.size()); }
  void toScaled(const double* raw, double* scaled) const;
  void toRaw(const double* scaled, double* raw) const;
  /// Factor applied to eps_q: 1 / min_k scale_k.
  double epsQFactor() const;
  /// The sample set in scaled inputs (outputs and eps_p unchanged, eps_q times epsQFactor()).
  SampleSet apply(const SampleSet& raw) const;
};

}  // namespace discern::abstraction
