#pragma once
/// \file inclusion_model.hpp
/// `InclusionModel`: a constrained piecewise affine inclusion model H (paper Sec. IV-C, eqs.
/// (19)-(21), with the corrections of docs/paper-reading.md, (19)-(21)), for any state dimension n:
///
///   state regions      R_i = {x : S_i x <= beta_i},                                    i = 1..q_s
///     (19)  A_lo,i x_t + h_lo,i + w_lo <= x_{t+1} <= A_up,i x_t + h_up,i + w_up   when x_t in R_i
///   constraint regions K_j = {x : G_j x <= g_j}   (G_j = Q_j T_x^z in the paper),      j = 1..q_y
///     (21)  B_j x_t <= b_j                                                         when x_t in K_j
///   outputs            y_t = C x_t + v_t,  v_t in V = [v_lo, v_up]                       (22f)
///
/// Every state of a behaviour lies in one state region and (when constraint regions are given)
/// in one constraint region (docs/paper-reading.md, Theorem 1: "the domain constraint is part of the
/// model"). (19) is used with the noise box folded in (w_lo on the lower, w_up on the upper side);
/// the paper's (22a)/(22b) with one w_t in both is the same set whenever
/// A_lo x + h_lo <= A_up x + h_up.
///
/// `domain` is a finite box containing every state of every behaviour: the bounding box of the
/// union of the state regions, intersected with that of the constraint regions and with the
/// optional user box `state_bounds`. It gives the big-M constants and starts the interval
/// propagation (bound_tightening.hpp). `finalize()` computes it and validates the model.
///
/// \code
///   InclusionModel m;
///   m.name = "switched";  m.state_names = {"x"};  m.output_names = {"y"};
///   m.C = Matrix::Identity(1, 1);
///   m.W = Box::uniform(1, -0.1, 0.1);  m.V = Box::uniform(1, -0.2, 0.2);
///   StateRegion r;  r.S = ...; r.beta = ...; r.A_lo = r.A_up = ...; r.h_lo = ...; r.h_up = ...;
///   m.regions.push_back(r);
///   m.finalize();            // throws core::InputError naming the model and the field
/// \endcode
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace discern::discrimination {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

/// A box [lo, hi] (entries may be +-inf before `finalize`).
struct Box {
  Vector lo, hi;

  static Box uniform(int n, double lo, double hi);
  static Box unbounded(int n);
  int dim() const { return static_cast<int>(lo.size()); }
  bool empty(double tol = 0.0) const;  ///< some lo_k > hi_k + tol
  bool contains(const Vector& x, double tol = 0.0) const;
  bool finite() const;
  Box intersect(const Box& other) const;
  Box hull(const Box& other) const;  ///< smallest box containing both
};

/// One state region of (19): {x : S x <= beta} with its affine bounds of the successor.
struct StateRegion {
  Matrix S;     ///< rows x n
  Vector beta;  ///< rows
  Matrix A_lo, A_up;  ///< n x n
  Vector h_lo, h_up;  ///< n
};

/// One constraint region of (21): {x : G x <= g} with B x <= b.
struct ConstraintRegion {
  Matrix G;  ///< rows x n
  Vector g;
  Matrix B;  ///< rows x n
  Vector b;
};

struct InclusionModel {
  std::string name;
  std::vector<std::string> state_names;   ///< n names
  std::vector<std::string> output_names;  ///< p names (the columns of a trajectory CSV)
  Matrix C;  ///< p x n output matrix
  Box W;     ///< process noise box (n)
  Box V;     ///< measurement noise box (p)
  std::vector<StateRegion> regions;                  ///< q_s >= 1
  std::vector<ConstraintRegion> constraint_regions;  ///< q_y >= 0 (none: no constraint)
  Box state_bounds;  ///< optional user bounds on the states (empty vectors = none)
  Box domain;        ///< computed by finalize(): finite box holding every state

  int stateDim() const { return static_cast<int>(state_names.size()); }
  int outputDim() const { return static_cast<int>(output_names.size()); }

  /// Checks every size and value (finite, W and V with lo <= hi, ...) and computes `domain`.
  /// Throws core::InputError("model NAME", 0, "regions[3].A_lo", "...") naming the field.
  void finalize();
  /// The same checks without computing the domain (finalize() calls it).
  void validate() const;
};

/// The bounding box of the states allowed by the regions of `m` (see `domain` above), computed
/// by interval propagation over the rows of each region. Throws core::InputError if some state
/// stays unbounded (then give `state_bounds`).
Box computeDomain(const InclusionModel& m);

}  // namespace discern::discrimination
