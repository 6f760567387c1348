#pragma once
/// \file certified_shift.hpp
/// A certified shift of a pair of affine bounds over a box: numbers s_up, s_lo with
///     E_up q + F_up + s_up >= f_up_D(q)   and   E_lo q + F_lo - s_lo <= f_lo_D(q)
/// for every q of the box (proven, not sampled), as small as a tolerance allows. It replaces
/// Prop. 2's sigma in step 5 of Algorithm 2 (`ShiftRule::Certified`).
///
/// The argument (upper side; the lower side is the same with the signs turned). Prop. 1 gives
/// f_up_D = min_j c_j with the cones c_j(q) = u_j + L ||q - q_j||, u_j = p_j + eps_t,j. On a box C,
///     max_C (f_up_D - plane) <= min_j max_C (c_j - plane),                       (f_up_D <= c_j)
/// and c_j - plane is convex (every norm is convex, and subtracting an affine function keeps
/// convexity), so its maximum over the box C is attained at one of its 2^n vertices:
///     max_C (c_j - plane) = max_{v in Ver(C)} (c_j(v) - plane(v)).
/// Any subset of the cones gives an upper bound; the k cones lowest at the centre of C are taken
/// (k-d tree, DataDrivenBounds::bestCones). Lower side: plane_lo - f_lo_D =
/// min_j (plane_lo - l_j + L ||q - q_j||) with l_j = p_j - eps_t,j, concave cones turned into
/// convex ones by the sign, the same bound.
///
/// Branch and bound (as in Lipschitz global optimization): the cells of a grid over the box are
/// bounded as above; the cell with the largest bound is split in two across its longest side
/// while that bound exceeds the largest excess found at a point (the exact value
/// f_up_D(c) - plane(c) at each cell centre c) by more than the tolerance, or until the split
/// budget is spent. The shift is the largest bound over the cells: certified at every stage, and
/// as the cells shrink it tends to the maximum excess (within L times the cell radius).
///
/// The vertex maximum of L ||v - q_j|| + g.v needs no enumeration for the 1-norm (separable) and
/// the inf-norm (max_v max_k = max_k max_v, each separable); the 2-norm enumerates the vertices
/// up to 12 inputs and above that bounds the norm term and the linear term apart. A relative
/// 1e-12 of the magnitudes involved is added for the rounding of the evaluation.
///
/// \code
///   const Grid grid(box, 0.1);
///   const ShiftResult s = certifiedShift(bounds, planes, grid, ShiftOptions{});
///   planes.F_up += s.upper;  planes.F_lo -= s.lower;   // now f_lo_pwa <= f_lo_D <= f_up_D <= f_up_pwa on box
/// \endcode
#include <cstddef>
#include <vector>

#include "abstraction/affine_abstraction.hpp"
#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/grid.hpp"

namespace discern::abstraction {

/// Step 5 of Algorithm 2: Prop. 2's sigma on both sides (the paper), or the certified shifts of
/// this file, each side its own (never above sigma: the smaller of the two is taken, both valid).
enum class ShiftRule { Proposition2, Certified };

struct ShiftOptions {
  int cones = 4;                      ///< cones tried per cell: the k lowest at its centre (<= 64)
  /// Stop splitting when the largest bound is within tolerance of the largest excess found:
  /// tolerance = absolute_tolerance + relative_tolerance * scale (scale: the caller's measure of
  /// the band, e.g. Lemma 1's theta; see certifiedShift).
  double relative_tolerance = 0.01;
  double absolute_tolerance = 1e-9;
  std::size_t max_splits = 20000;     ///< cell splits per side; 0: the bound of the grid cells alone
};

struct ShiftResult {
  double upper = 0.0;          ///< certified s_up (may be negative: the plane is above f_up_D with room)
  double lower = 0.0;          ///< certified s_lo
  double upper_found = 0.0;    ///< the largest f_up_D - plane_up found at a point (<= upper)
  double lower_found = 0.0;    ///< the largest plane_lo - f_lo_D found at a point (<= lower)
  std::vector<double> upper_at, lower_at;  ///< the points of upper_found, lower_found
  bool converged = true;       ///< both sides stopped within the tolerance (not by max_splits)
  std::size_t cells = 0;       ///< cells bounded, both sides
};

/// Certified shifts of `planes` over grid.box(), starting from the cells of `grid`.
/// `scale` (>= 0) sets the relative tolerance's unit (Lemma 1's theta in Algorithm 2).
ShiftResult certifiedShift(const DataDrivenBounds& bounds, const AffinePair& planes, const Grid& grid,
                           const ShiftOptions& options, double scale = 1.0);

/// max over the vertices v of [lo, hi] of L ||v - c|| + g.v (exact for the 1- and inf-norm and
/// for the 2-norm up to 12 inputs; above that an upper bound).
double vertexMaximum(Norm norm, double L, const double* c, const double* g, const double* lo, const double* hi,
                     int n);

}  // namespace discern::abstraction
