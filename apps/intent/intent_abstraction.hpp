#pragma once
/// \file intent_abstraction.hpp
/// The abstraction stage of the intent pipeline: for one intent's samples of f^x, f^y (inputs
/// [p_x, v_x, p_y, v_y]) and f^c (inputs [p_x, v_x, v_y]), the pipeline of
/// abstraction/abstraction_builder.hpp: input scaling (each input to [0, 1] over the training
/// data), Algorithm 1 (delta_q), the Lipschitz constant (eq. (3)), the data-driven bounds
/// (Prop. 1) once (`buildFunctionData`), then for each number of regions N the piecewise-affine
/// abstraction (Alg. 3 with Alg. 2) with N pieces along the split state dimensions, refined
/// (abstraction/refinement.hpp) up to `max_regions` regions that follow the data unless
/// `refine` is off, with the certified shift unless `shift` says Prop. 2's sigma, and its
/// soundness check (15) and informativeness (`addPwa`). The split dimensions are an open choice
/// of the paper (docs/paper-reading.md, Alg. 3); the default is p_x. `addPwa` with
/// `paper = true` builds the paper's variant instead (Prop. 2's sigma, N fixed pieces, the
/// regions' margin `margin`), the comparison the report shows beside the refined one.
///
/// Noise: the raw per-input noise bounds n_k (intent_samples.hpp) are a box for every sample,
/// so in scaled inputs eps_q = ||(n_k / scale_k)_k|| in the chosen norm (exact for the norm,
/// instead of the conservative 1/min scale of per-sample noise).
///
/// \code
///   FunctionModel f = buildFunctionData("a_x", kFxInputs, samples.fx, noise_x, options);
///   for (int n : {2, 3, 4}) addPwa(f, n, options);   // f.pwa[i], f.soundness[i] per N
/// \endcode
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "abstraction/abstraction_builder.hpp"
#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/informativeness.hpp"
#include "abstraction/norm.hpp"
#include "abstraction/pwa_abstraction.hpp"
#include "abstraction/soundness_check.hpp"
#include "apps/intent/intent_samples.hpp"

namespace discern::apps::intent {

struct AbstractionStageOptions {
  abstraction::Norm norm = abstraction::Norm::Inf;
  double delta_q = 0.03;       ///< Alg. 1 merge radius (scaled inputs)
  double resolution = 0.25;    ///< Alg. 2 grid resolution r (scaled inputs)
  /// Fixed partition: region margin around the data (scaled), also added to the bound box. The
  /// margin used is at least the data's own (FunctionModel::margin_data).
  double margin = 0.25;
  double lipschitz_factor = 1.0;  ///< L used = factor * estimate (3)
  std::vector<int> split_states = {0};  ///< state indices split into N pieces (0 p_x)
  abstraction::ShiftRule shift = abstraction::ShiftRule::Certified;  ///< step 5 of Alg. 2
  /// Refine the N pieces adaptively (false: the fixed partition). Off by default: the refined
  /// models' regions follow the data, and the transit-time MILPs of Table I over them (one model
  /// inside its domain for T steps) take minutes where the fixed partition's take a second.
  bool refine = false;
  int max_regions = 16;        ///< the refinement's budget of regions per function
  double band_ratio = 2.0;     ///< the refinement's target (band <= ratio x f_D band at the samples)
  double data_margin = -1.0;   ///< refinement: outer-face margin (scaled); < 0: delta_q + the input noise
  bool local_lipschitz = false;  ///< each region's own estimate (3) (abstraction/local_lipschitz.hpp)
  int threads = 0;
};

/// One unknown function (f^x, f^y or f^c) of one intent.
struct FunctionModel {
  std::string name;                     ///< "a_x", "a_y", "p_y"
  std::vector<int> state_of_input;      ///< state index of each input
  abstraction::SampleSet raw;           ///< training samples, raw units
  /// The data side (abstraction::buildBounds): scaling, points after Alg. 1, the estimate (3),
  /// the L used (factor * estimate), the scaled input noise, the bounds of Prop. 1.
  abstraction::Abstraction data;
  /// The domain margin grounded in the data (scaled inputs): the largest eps_q of the points
  /// after Alg. 1, the input noise plus the spread of a merged cluster (docs/paper-reading.md,
  /// (16)), so that the true inputs of every training sample lie inside the regions.
  double margin_data = 0.0;
  double margin_used = 0.0;  ///< max(--margin, margin_data): the regions' margin
  std::vector<abstraction::PwaAbstraction> pwa;           ///< per number of regions
  std::vector<abstraction::SoundnessReport> soundness;    ///< per number of regions
  std::vector<double> band_mean, band_max;                ///< at the raw training points, per N
  std::vector<std::size_t> outside;                       ///< training points outside the domain, per N
  std::vector<abstraction::Informativeness> info;         ///< at the raw training points and in their box, per N
  double seconds_data = 0.0;                              ///< scaling + Alg. 1 + (3) + index
  std::vector<double> seconds_pwa;                        ///< per N (abstraction + check)
};

/// The three unknown functions of one intent's vehicle model (Sec. V): the accelerations
/// f^x = a_x(p_x, v_x, p_y, v_y), f^y = a_y(p_x, v_x, p_y, v_y) and the lateral position
/// f^c = p_y(p_x, v_x, v_y).
struct IntentFunctions {
  FunctionModel a_x;  ///< f^x
  FunctionModel a_y;  ///< f^y
  FunctionModel p_y;  ///< f^c
  /// The three in the paper's order f^x, f^y, f^c.
  std::array<const FunctionModel*, 3> all() const { return {&a_x, &a_y, &p_y}; }
  std::array<FunctionModel*, 3> all() { return {&a_x, &a_y, &p_y}; }
};

/// Data side of one function: scaling, Alg. 1, (3), Prop. 1 bounds.
FunctionModel buildFunctionData(std::string name, std::vector<int> state_of_input, const abstraction::SampleSet& raw,
                                const std::vector<double>& input_noise, const AbstractionStageOptions& options);

/// Adds the piecewise-affine abstraction with `regions` pieces along the split states (refined
/// up to options.max_regions when options.refine), or with `paper` the paper's variant.
void addPwa(FunctionModel& f, int regions, const AbstractionStageOptions& options, bool paper = false);

/// The f^c band of the model: the abstraction of g^c widened by the relation half-width
/// (NoiseBounds::py_relation) on both sides, in its planes, theta, bands and informativeness.
/// Applied after the soundness check of the abstraction of g^c.
void widenBands(FunctionModel& f, double width);

/// f^x and f^y (the same inputs) with one refined partition, as the paper gives them one
/// partition (abstraction/refinement.hpp, refinePartitionJoint); without options.refine, addPwa
/// for each (the fixed partition of N pieces is the same for both anyway).
void addPwaJoint(FunctionModel& fx, FunctionModel& fy, int regions, const AbstractionStageOptions& options);

/// The options of the paper's variant: Prop. 2's sigma, the fixed partition.
AbstractionStageOptions paperVariant(const AbstractionStageOptions& options);

/// The pieces per input for N regions (N on the inputs that are split states, 1 elsewhere).
std::vector<int> piecesFor(const std::vector<int>& state_of_input, const std::vector<int>& split_states, int regions);

}  // namespace discern::apps::intent
