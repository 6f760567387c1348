#pragma once
/// \file bound_tightening.hpp
/// Interval propagation over a horizon of T steps, before any MILP is built.
///
/// For each model copy c and step t a box X^c_t and the sets of state regions / constraint
/// regions that can still hold x^c_t. One pass at step t and region i runs interval bound
/// tightening (FBBT) on the rows of region i over the joint box (X_t, X_{t+1}):
///     S_i x_t <= beta_i,   x_{t+1} - A_up,i x_t <= h_up,i + w_up,   A_lo,i x_t - x_{t+1} <= -h_lo,i - w_lo
/// (forward and backward at once); region i is ruled out at t if the box becomes empty, and
///     X_t <- hull_i (X_t tightened by region i),   X_{t+1} <- X_{t+1} ∩ hull_i (...).
/// Constraint regions (21) likewise on G_j x <= g_j, B_j x <= b_j; outputs on
///     invalidation:  y_t - v_up <= C x_t <= y_t - v_lo,
///     detection:     v^b_lo - v^a_up <= C^a x^a_t - C^b x^b_t <= v^b_up - v^a_lo   (22f, y eliminated).
/// Sweeps go forward t = 0..T-1 then backward, repeated up to `max_passes` times or until no
/// bound moves by more than `min_change`. Only points that violate a constraint are removed, so
/// every behaviour of the MILP (and every simulated trajectory of the model) stays inside.
#include <utility>
#include <vector>

#include "discrimination/inclusion_model.hpp"

namespace discern::discrimination {

struct TighteningOptions {
  bool enabled = true;
  int max_passes = 6;        ///< forward + backward sweeps
  int fbbt_rounds = 4;       ///< rounds over the rows of one region per step
  double min_change = 1e-7;  ///< a pass that moves no bound by more than this (relative) stops
  double feasibility_tol = 1e-9;  ///< a box with lo > hi + this is empty
};

/// The propagated boxes of one model copy over the horizon.
struct HorizonBoxes {
  std::vector<Box> x;                          ///< X_t, t = 0..T-1
  std::vector<std::vector<char>> region_possible;      ///< [t][i] state region i may hold x_t
  std::vector<std::vector<char>> constraint_possible;  ///< [t][j] constraint region j may hold
  bool empty = false;  ///< some step has no possible region: no behaviour at all
};

/// Output data seen by one model copy: rows of y (T x p), NaN = not measured.
struct OutputWindow {
  Matrix y;  ///< T x p
};

/// Propagates a single model over T steps, optionally with measured outputs (invalidation).
/// `start` (optional, size T) gives initial boxes to intersect with (reuse across windows).
HorizonBoxes tightenSingle(const InclusionModel& m, int T, const OutputWindow* outputs,
                           const TighteningOptions& opt, const std::vector<Box>* start = nullptr);

/// Propagates two model copies over T steps coupled by common outputs (Theorem 1).
/// Returns {boxes of a, boxes of b}; both are marked empty if either is.
std::pair<HorizonBoxes, HorizonBoxes> tightenPair(const InclusionModel& a, const InclusionModel& b,
                                                  int T, const TighteningOptions& opt);

}  // namespace discern::discrimination
