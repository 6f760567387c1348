#pragma once
/// \file incremental_abstraction.hpp
/// Affine abstraction of the data-driven bounds over one box: Algorithm 2 (incremental) or one
/// LP over all grid points (one-shot), then step 5: the shift, sigma from Prop. 2 or the
/// certified shifts of certified_shift.hpp.
///
/// Alg. 2 reading: the grid (resolution r, grid.hpp) is grown from its centre, one layer of
/// grid indices per increment: R_k = grid points with index within k of the centre index in
/// every dimension (clipped to the grid). Increment k solves Lemma 1 on the new points
/// R_k \ R_{k-1} (17a), the corners V_{k-1} of R_{k-1}'s box (17b), and the corners of R_k's box
/// (17c; these are the vertices of Conv(C'_k)). Since (17b) makes the new planes dominate the old
/// ones on the old box, the final planes bound f_D at every grid point.
///
/// Guarantee: the planes are repaired at every grid point (affine_abstraction.hpp), then
/// shifted by sigma (Prop. 2, with L converted to the 2-norm as in docs/paper-reading.md, Prop. 2,
/// and delta the cell diameter), or by the certified shifts (each side its own, and never more
/// than sigma, which is valid as well): f_lo_pwa <= f_lo_D and f_up_D <= f_up_pwa everywhere on
/// the box.
#include <cstddef>

#include "abstraction/affine_abstraction.hpp"
#include "abstraction/certified_shift.hpp"
#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/grid.hpp"
#include "abstraction/local_lipschitz.hpp"

namespace discern::abstraction {

enum class AbstractionMode { Incremental, OneShot };

struct AbstractionOptions {
  double resolution = 0.1;  ///< r: the largest grid cell side (scaled units)
  int min_intervals = 1;    ///< at least this many grid intervals per input
  AbstractionMode mode = AbstractionMode::Incremental;
  ErrorNorm error = ErrorNorm::Inf;  ///< Lemma 1 objective (the 1-norm variant: one-shot only)
  SigmaRule sigma_rule = SigmaRule::Proposition2;  ///< which sigma of Prop. 2
  ShiftRule shift = ShiftRule::Proposition2;       ///< step 5: sigma, or the certified shifts
  ShiftOptions shift_options;                      ///< of ShiftRule::Certified
  /// The region's own Lipschitz constant (local_lipschitz.hpp): the box is abstracted against
  /// the bounds of the samples within one grid cell of it, with their estimate (3).
  bool local_lipschitz = false;
  LocalLipschitzOptions local;
  lp::Options lp;
};

struct BoxAbstraction {
  Box box;
  std::vector<int> intervals;  ///< grid intervals per dimension
  AffinePair planes;           ///< final bounds, shifts included: f_lo_pwa, f_up_pwa
  double theta_lp = 0.0;       ///< the last LP's theta (largest gap at the box corners, no shift)
  double sigma = 0.0;          ///< Prop. 2's error for this grid (computed for every rule)
  double shift_up = 0.0;       ///< added to F_up (sigma, or the certified s_up)
  double shift_lo = 0.0;       ///< subtracted from F_lo
  ShiftResult certified;       ///< the certified shifts' details (ShiftRule::Certified)
  double theta = 0.0;          ///< largest gap f_up_pwa - f_lo_pwa at the box corners (shifts included)
  double fd_band_max = 0.0;    ///< largest f_up_D - f_lo_D at the grid points
  double lipschitz = 0.0;      ///< the L of the bounds sandwiched (the local one if local_lipschitz)
  bool local_lipschitz = false;  ///< the planes sandwich the local bounds of `lipschitz_box`
  Box lipschitz_box;
  double repair_shift = 0.0;   ///< largest shift the repair applied (LP tolerance scale)
  std::size_t grid_points = 0;
  int lp_solves = 0;
  long lp_iterations = 0;
};

/// Throws core::InputError if an LP does not solve to optimality (reported with its status).
BoxAbstraction abstractBox(const DataDrivenBounds& bounds, const Box& box, const AbstractionOptions& options);

}  // namespace discern::abstraction
