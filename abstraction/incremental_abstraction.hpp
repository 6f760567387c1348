#pragma once
/// \file incremental_abstraction.hpp
/// Affine abstraction of the data-driven bounds over one box: Algorithm 2 (incremental) or one
/// LP over all grid points (one-shot), then sigma from Prop. 2 (step 5).
///
/// Alg. 2 reading: the grid (resolution r, grid.hpp) is grown from its centre, one layer of
/// grid indices per increment: R_k = grid points with index within k of the centre index in
/// every dimension (clipped to the grid). Increment k solves Lemma 1 on the new points
/// R_k \ R_{k-1} (17a), the corners V_{k-1} of R_{k-1}'s box (17b), and the corners of R_k's box
/// (17c; these are the vertices of Conv(C'_k)). Since (17b) makes the new planes dominate the old
/// ones on the old box, the final planes bound f_D at every grid point.
///
/// Guarantee: the planes are repaired at every grid point (affine_abstraction.hpp), then
/// shifted by sigma (Prop. 2, with L converted to the 2-norm as in docs/paper-notes.md, Prop. 2,
/// and delta the cell diameter): f_lo_pwa <= f_lo_D and f_up_D <= f_up_pwa everywhere on the box.
#include <cstddef>

#include "abstraction/affine_abstraction.hpp"
#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/grid.hpp"

namespace discern::abstraction {

enum class AbstractionMode { Incremental, OneShot };

struct AbstractionOptions {
  double resolution = 0.1;  ///< r: the largest grid cell side (scaled units)
  AbstractionMode mode = AbstractionMode::Incremental;
  ErrorNorm error = ErrorNorm::Inf;  ///< Lemma 1 objective (the 1-norm variant: one-shot only)
  SigmaRule sigma_rule = SigmaRule::Proposition2;
  lp::Options lp;
};

struct BoxAbstraction {
  Box box;
  std::vector<int> intervals;  ///< grid intervals per dimension
  AffinePair planes;           ///< final bounds, sigma included: f_lo_pwa, f_up_pwa
  double theta_lp = 0.0;       ///< the last LP's theta (largest gap at the box corners, no sigma)
  double sigma = 0.0;          ///< Prop. 2 error added on each side
  double theta = 0.0;          ///< largest gap f_up_pwa - f_lo_pwa at the box corners (sigma included)
  double repair_shift = 0.0;   ///< largest shift the repair applied (LP tolerance scale)
  std::size_t grid_points = 0;
  int lp_solves = 0;
  long lp_iterations = 0;
};

/// Throws core::InputError if an LP does not solve to optimality (reported with its status).
BoxAbstraction abstractBox(const DataDrivenBounds& bounds, const Box& box, const AbstractionOptions& options);

}  // namespace discern::abstraction
