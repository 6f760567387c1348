#pragma once
/// \file horizon_milp.hpp
/// The MILP of Theorems 1 and 2 over a horizon of T steps, as a core::Model (feasibility
/// problem, zero objective), and the record of one solve of it.
///
/// Per model copy, step t = 0..T-1: state columns x_t (bounds from bound_tightening.hpp);
/// per state region i possible at t (after propagation):
///   (22c) S_i x_t <= beta_i,  and for t < T-1:  (22a)/(22b) with (19)'s noise box:
///         x_{t+1} - A_up,i x_t <= h_up,i + w_up,    A_lo,i x_t - x_{t+1} <= -(h_lo,i + w_lo);
/// and per constraint region j possible at t: (22e) G_j x_t <= g_j, (22d) B_j x_t <= b_j.
/// Mode selection:
///   - one region possible at t: its rows are plain rows (a = 1 fixed, no binary);
///   - none possible: the problem is infeasible (proved by propagation, no MILP);
///   - several: binaries a_{i,t}, (22i) sum_i a_{i,t} = 1, and per region either
///       Sos1:  row - s_{i,t} <= rhs, s_{i,t} >= 0, SOS-1 {a_{i,t}, s_{i,t}}        (22h)
///              (s bounded above by the largest big-M of its rows: a valid bound, since a
///              larger s relaxes nothing further)
///       BigM:  row <= rhs + M_r (1 - a_{i,t}),  M_r = max over the box of row - rhs;
///       Hull:  (Balas' disjunctive formulation) z = sum_i u_i, a_i lo_i <= u_i <= a_i hi_i,
///              row(u_i) <= rhs a_i, where z = (x_t, x_{t+1}) and [lo_i, hi_i] is the box
///              tightened by region i: the LP relaxation of one step is the convex hull of the
///              union of the regions' sets, much tighter than big-M or SOS-1 (more columns).
///   Rows that hold for every point of the box are left out; regions ruled out by propagation
///   have a_{i,t} = 0 and no rows at all.
/// Outputs: (22f) with y and v eliminated (see bound_tightening.hpp), or (23h) with data.
#include <cstdint>
#include <string>

#include "core/model.hpp"
#include "core/status.hpp"
#include "discrimination/bound_tightening.hpp"
#include "discrimination/inclusion_model.hpp"
#include "milp/milp_options.hpp"

namespace discern::discrimination {

/// Auto: big-M with a node budget (fast on feasible instances and easy proofs), then, if that
/// stops undecided, hull in the remaining time (proofs the big-M tree cannot close, e.g. many
/// regions with similar dynamics). build*Milp with Auto builds the big-M model.
enum class Formulation { Sos1, BigM, Hull, Auto };

/// "sos1" / "bigm" / "hull" / "auto"; parseFormulation throws core::InputError on anything else.
const char* toString(Formulation f);
Formulation parseFormulation(const std::string& text);

/// The answer of one feasibility MILP, three-valued: a limit or numerical trouble is Unknown and
/// never taken as a proof of infeasibility.
enum class Feasibility { Feasible, Infeasible, Unknown };
const char* toString(Feasibility f);

/// Options of one horizon MILP build + solve.
struct HorizonOptions {
  Formulation formulation = Formulation::Auto;  ///< see Formulation (benchmarks/discrimination)
  std::int64_t auto_bigm_node_limit = 25;       ///< Auto: nodes of the big-M attempt
  TighteningOptions tightening;
  double time_limit = core::kInf;     ///< seconds per MILP; +infinity: none
  std::int64_t node_limit = 100000000;
  /// "" = no export; else every MILP written there, a horizon decided by propagation as its
  /// MILP before propagation (horizon_builder.hpp, buildAndSolve)
  std::string export_mps_dir;
  /// The part of a detection MILP's file name after the model names: "" = N<regions> from the
  /// models (N2 when both have 2 state regions, N2-1 when they differ); a caller that builds
  /// the models for a number of regions passes its own (the intent study: N<regions>).
  std::string export_tag;
  double redundancy_tol = 1e-9;       ///< a row with max over the box <= rhs + this is dropped
};

/// The MILP engine's options for one horizon MILP: feasibility mode (the first feasible point
/// answers) and the limits of `opt`. benchmarks/discrimination solves the exported MPS files
/// with these same options.
milp::Options horizonSolveOptions(const HorizonOptions& opt);

/// Everything measured about one solve (one T of a search, one window of invalidation).
struct SolveRecord {
  int T = 0;
  Feasibility answer = Feasibility::Unknown;
  core::Status status = core::Status::NotSolved;  ///< of the MILP (Infeasible if propagation)
  bool by_propagation = false;  ///< decided without a MILP (empty box / no region possible)
  int rows = 0, cols = 0, binaries = 0, sos_sets = 0;
  int binaries_fixed = 0;  ///< region binaries removed by propagation (region ruled out / unique)
  std::int64_t nodes = 0;
  double build_seconds = 0.0;  ///< propagation + model building
  double solve_seconds = 0.0;
  std::string mps_file;  ///< written file ("" if no export)
  Formulation formulation = Formulation::Auto;  ///< the formulation of the solve that answered
};

}  // namespace discern::discrimination
