#pragma once
/// \file pwa_abstraction.hpp
/// `PwaAbstraction`: the value the abstraction module hands on (DESIGN.md): regions
/// {q : S_i q <= beta_i} in scaled inputs, each with affine bounds (E_lo, F_lo, E_up, F_up),
/// its shifts (sigma or the certified ones), theta and statistics, plus every parameter that
/// produced it. The union of the regions
/// is the domain. Plain fields: apps/ serializes them (JSON), nothing here depends on a format.
///
/// Scaled inputs: s = (q - offset) / scale (input_scaling.hpp). `rawRegion` converts a region to
/// raw inputs (E_raw = E / scale, F_raw = F - E . (offset / scale)); the conversion rounds, so
/// checks of the guarantee are made in scaled inputs.
#include <optional>
#include <vector>

#include "abstraction/affine_abstraction.hpp"
#include "abstraction/grid.hpp"
#include "abstraction/incremental_abstraction.hpp"
#include "abstraction/input_scaling.hpp"
#include "abstraction/norm.hpp"

namespace discern::abstraction {

/// How informative the bounds are on one region.
struct RegionStats {
  std::size_t data_points = 0;  ///< samples inside the region
  double band_mean = 0.0;       ///< mean of f_up_pwa - f_lo_pwa at those samples
  double band_max = 0.0;        ///< largest such band
  double band_mean_relative = 0.0;  ///< band_mean / (max p - min p) of the data (0 if range 0)
  double band_max_relative = 0.0;
};

struct PwaRegion {
  Box box;                     ///< the region (scaled inputs)
  std::vector<double> S;       ///< row-major 2n x n: [I; -I]
  std::vector<double> beta;    ///< [hi; -lo]
  std::vector<int> cell;       ///< index of the partition cell per dimension (refinement: empty)
  std::vector<int> intervals;  ///< grid intervals per dimension (resolution r)
  AffinePair planes;           ///< E_lo, F_lo, E_up, F_up (shifts included)
  double theta = 0.0;          ///< largest gap at the corners (shifts included)
  double theta_lp = 0.0;       ///< gap without the shifts
  double sigma = 0.0;          ///< Prop. 2's sigma of the region's grid
  double shift_up = 0.0;       ///< applied to F_up: sigma, or the certified s_up (<= sigma)
  double shift_lo = 0.0;       ///< applied to F_lo
  double fd_band_max = 0.0;    ///< largest f_up_D - f_lo_D at the region's grid points
  /// The L of the bounds this region sandwiches: the global L, or the region's own estimate
  /// (local_lipschitz.hpp) over the samples in `lipschitz_box`.
  double lipschitz = 0.0;
  bool local_lipschitz = false;
  Box lipschitz_box;           ///< local_lipschitz: the samples' box of the estimate (the region plus one grid cell)
  int lp_solves = 0;
  long lp_iterations = 0;
  RegionStats stats;
};

struct PwaAbstraction {
  // ---- parameters that produced it ----
  InputScaling scaling;
  Norm norm = Norm::Inf;
  double lipschitz = 0.0;
  double delta_q = 0.0;
  double resolution = 0.1;
  std::vector<int> pieces;     ///< partition pieces per dimension
  AbstractionMode mode = AbstractionMode::Incremental;
  ErrorNorm error = ErrorNorm::Inf;
  SigmaRule sigma_rule = SigmaRule::Proposition2;
  ShiftRule shift = ShiftRule::Proposition2;
  int min_points = 1;
  bool shrink_to_data = true;
  double margin = 0.0;
  /// Adaptive refinement (refinement.hpp): 0 = the fixed partition of `pieces`.
  int max_regions = 0;
  double band_ratio = 0.0;     ///< its target (largest band <= ratio x largest f_D band)
  bool local_lipschitz = false;
  Box bound;                   ///< the box that was partitioned (scaled inputs)
  double output_range = 0.0;   ///< max p - min p of the data

  // ---- result ----
  std::vector<PwaRegion> regions;

  int dim() const { return bound.dim(); }
  /// First region containing q (scaled inputs), if any.
  std::optional<std::size_t> findRegion(const double* q) const;
  /// f_lo_pwa and f_up_pwa at q (scaled); false if q is outside the domain.
  bool evaluate(const double* q, double& lower, double& upper) const;
  /// The same for raw inputs.
  bool evaluateRaw(const double* q_raw, double& lower, double& upper) const;
  /// A region expressed in raw inputs.
  PwaRegion rawRegion(std::size_t i) const;
};

/// Builds S = [I; -I], beta = [hi; -lo] for a box.
void boxToHalfspaces(const Box& box, std::vector<double>& S, std::vector<double>& beta);

}  // namespace discern::abstraction
