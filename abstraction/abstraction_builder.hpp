#pragma once
/// \file abstraction_builder.hpp
/// The whole abstraction pipeline of Sec. IV in one call, from raw samples to a checked
/// piecewise-affine abstraction:
///   1. input scaling (input_scaling.hpp) and the scaled input noise,
///   2. Algorithm 1, the pre-processing with merge radius delta_q (preprocessing.hpp),
///   3. the Lipschitz constant: given, or a factor times the estimate (3) (lipschitz_estimate.hpp),
///   4. the data-driven bounds f_lo_D, f_up_D of Proposition 1 and their index (data_driven_bounds.hpp),
///   5. Algorithm 3, the partition, with Algorithm 2 or the one-shot LP per region (partition.hpp),
///      or its adaptive refinement (refinement.hpp) when `max_regions` > 0; step 5 of Algorithm 2
///      shifts the planes by Prop. 2's sigma or by certified shifts (certified_shift.hpp),
///   6. the soundness check (15): f_lo_pwa <= f_lo_D <= f_up_D <= f_up_pwa on dense samples
///      (soundness_check.hpp).
/// Steps 1-4 depend on the data alone and 5-6 on the partition, so `buildBounds` and `buildPwa`
/// run them apart: several partitions of the same data (the intent study's N = 2, 3, 4) share
/// steps 1-4.
///
/// Input noise, in scaled inputs s = (q - offset) / scale, is one of:
///   - each sample's own eps_q (BuildOptions::input_noise empty): ||D^-1 dq|| <= eps_q / min_k
///     scale_k (D = diag(scale)), conservative for every norm (InputScaling::apply);
///   - one raw noise box |dq_k| <= n_k for every sample (input_noise = n): the scaled box has
///     the corners (+-n_k / scale_k)_k, so eps_q = ||(n_k / scale_k)_k|| in the chosen norm,
///     exact for that norm; the samples' own eps_q are not used.
///
/// \code
///   abstraction::BuildOptions o;
///   o.norm = abstraction::Norm::Inf;
///   o.delta_q = 0.01;              // Alg. 1 radius, scaled inputs
///   o.pieces = {3, 3};             // Alg. 3: 3 x 3 cells
///   o.resolution = 0.1;            // Alg. 2 grid
///   const abstraction::Abstraction a = abstraction::build(samples, o);
///   if (!a.soundness.ok) ...       // the guarantee (15) failed somewhere: a.soundness.worst
///   double lo, up;
///   a.pwa.evaluateRaw(q_raw, lo, up);
/// \endcode
///
/// Variants join as BuildOptions fields whose defaults keep the paper's steps (Prop. 2's sigma,
/// the fixed partition of `pieces`), so callers that do not set them are unchanged; the command
/// line chooses the certified shift and, where asked, the refinement.
///
/// Refinement margin: the outer faces of a refined region lie at its samples plus `data_margin`;
/// by default (data_margin < 0) delta_q plus the largest scaled input noise of a sample, the
/// distance within which Algorithm 1 and the noise put the true inputs of the data.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "abstraction/affine_abstraction.hpp"
#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/incremental_abstraction.hpp"
#include "abstraction/input_scaling.hpp"
#include "abstraction/norm.hpp"
#include "abstraction/pwa_abstraction.hpp"
#include "abstraction/sample_set.hpp"
#include "abstraction/soundness_check.hpp"

namespace discern::abstraction {

struct BuildOptions {
  // ---- 1. scaling and noise -------------------------------------------------------------
  ScalingMode scaling = ScalingMode::DataRange;
  std::vector<double> scales;       ///< ScalingMode::User: one per input, > 0
  /// Empty: each sample's eps_q. Otherwise one raw noise bound per input for every sample
  /// (a box), eps_q = ||(n_k / scale_k)_k|| (see the file comment).
  std::vector<double> input_noise;

  // ---- 2., 3., 4. pre-processing, Lipschitz constant, bounds -------------------------------
  Norm norm = Norm::Inf;            ///< of (2), (3), (16) and the cones of Prop. 1
  double delta_q = 0.0;             ///< Alg. 1 merge radius (scaled inputs)
  std::optional<double> lipschitz;  ///< L (scaled inputs); none: lipschitz_factor * estimate (3)
  double lipschitz_factor = 1.0;

  // ---- 5. partition (Alg. 3) and each region (Alg. 2) -----------------------------------
  std::vector<int> pieces;          ///< per input (empty: 1 each)
  int min_points = 1;               ///< cells with fewer merged samples are dropped
  bool shrink_to_data = true;       ///< a region is its cell's samples' box plus `margin`
  double margin = 0.02;             ///< around a region's samples (scaled inputs)
  double bound_margin = 0.0;        ///< the partitioned box: the merged samples' box widened by this
  double resolution = 0.1;          ///< r of Alg. 2's grid (scaled inputs)
  AbstractionMode mode = AbstractionMode::Incremental;  ///< Alg. 2, or one LP over the grid
  ErrorNorm error = ErrorNorm::Inf;                     ///< Lemma 1 objective
  SigmaRule sigma_rule = SigmaRule::Proposition2;       ///< which sigma of Prop. 2
  ShiftRule shift = ShiftRule::Proposition2;            ///< step 5: sigma, or the certified shifts
  ShiftOptions shift_options;                           ///< of ShiftRule::Certified
  int min_intervals = 1;            ///< the least grid intervals per input of a region (refinement: >= 2)
  /// > 0: adaptive refinement (refinement.hpp) from the cells of `pieces` up to this many
  /// regions; `margin`, `bound_margin` and `shrink_to_data` are then not used.
  int max_regions = 0;
  double band_ratio = 2.0;          ///< refinement target: band <= ratio x f_D band (at the samples)
  double data_margin = -1.0;        ///< refinement: outer-face margin (scaled); < 0: see the file comment
  int min_split_points = 0;         ///< refinement: a child keeps at least this many samples; 0: 2n + 1
  /// Each region's own estimate (3) (local_lipschitz.hpp), times lipschitz_factor (1 when L is given).
  bool local_lipschitz = false;

  // ---- 6. check, and the whole run -----------------------------------------------------
  SoundnessOptions soundness;
  int threads = 0;                  ///< of every stage; 0 = hardware concurrency
  std::string source;               ///< what the samples are called in errors (a file, a function)
};

/// Wall-clock seconds of each stage.
struct BuildSeconds {
  double preprocess = 0.0;  ///< scaling and Alg. 1
  double lipschitz = 0.0;   ///< eq. (3) (0 when L is given)
  double bounds = 0.0;      ///< the index of Prop. 1
  double partition = 0.0;   ///< Alg. 3 with Alg. 2 per region
  double soundness = 0.0;   ///< the check (15)
};

struct Abstraction {
  // ---- data side (buildBounds) ----
  InputScaling scaling;
  std::size_t raw_points = 0;
  std::size_t merged_points = 0;   ///< after Alg. 1
  double eps_q_scaled = 0.0;       ///< the scaled box noise (BuildOptions::input_noise), else 0
  double eps_q_max = 0.0;          ///< the largest scaled input noise of a sample (before Alg. 1)
  double delta_q = 0.0;            ///< Alg. 1's radius used
  bool lipschitz_estimated = false;
  double lipschitz_estimate = 0.0; ///< eq. (3) on the merged samples, when estimated
  double lipschitz = 0.0;          ///< the L of the bounds
  /// f_lo_D, f_up_D in scaled inputs; owns the merged samples (bounds->samples()).
  std::shared_ptr<const DataDrivenBounds> bounds;

  // ---- piecewise-affine side (buildPwa) ----
  PwaAbstraction pwa;
  SoundnessReport soundness;

  BuildSeconds seconds;
};

/// Steps 1-4: scaling, Alg. 1, L, the bounds of Prop. 1. Throws core::InputError (naming
/// options.source) on no samples, bad user scales, a noise box of the wrong size, or an
/// infinite estimate (3) (two merged samples share an input but differ beyond their noise).
Abstraction buildBounds(const SampleSet& raw, const BuildOptions& options);

/// Steps 5-6 over the bounds of `a`: sets a.pwa, a.soundness and their seconds.
void buildPwa(Abstraction& a, const BuildOptions& options);

/// Steps 5-6 for several abstractions of the same inputs (and the same scaling) with one
/// refined partition (refinement.hpp, refinePartitionJoint): options.max_regions must be > 0.
/// Throws core::InputError if the inputs differ in dimension or scaling.
void buildPwaJoint(const std::vector<Abstraction*>& abstractions, const BuildOptions& options);

/// Steps 1-6.
Abstraction build(const SampleSet& raw, const BuildOptions& options);

}  // namespace discern::abstraction
