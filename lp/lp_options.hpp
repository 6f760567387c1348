#pragma once
/// \file lp_options.hpp
/// Every tolerance and switch of the LP engine, in one plain struct (no literals in the loops).
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>

namespace discern::lp {

/// How the dual simplex picks the leaving row (CHUZR, lp/dual_simplex.hpp): the largest
/// infeasibility^2 / w_r, with
///   SteepestEdge: w_r = ||e_r^T B^{-1}||^2 exactly, updated with tau = B^{-1} rho_r, one more
///                 FTRAN per iteration (Forrest & Goldfarb 1992, dual algorithm II);
///   Devex:        w_r approximates the norm of row r over a reference set of variables,
///                 updated by the growth term of the same update, no extra FTRAN; the pivot
///                 row gives the chosen row's weight exactly, and a weight 9 times off starts
///                 a new reference framework (Forrest & Goldfarb 1992, Sec. 5);
///   Dantzig:      w_r = 1.
/// Devex saves the FTRAN, a fifth of an iteration on the one-region detection LPs (same
/// iterations within 5%, 10-30% faster there), but on Netlib it takes more iterations (pilot87
/// 14,551 against 9,978), with every cost set to zero up to 8 times as many (pilot87 30,236
/// against 3,852), and leaves pilot without costs unsolved at 20 s (steepest edge: 4,698
/// iterations), so steepest edge is the default.
enum class DualPricing { SteepestEdge, Devex, Dantzig };

/// The simplex method of a cold start (from the slack basis). Warm starts (a basis from an
/// earlier solve, changed bounds) always continue with the dual simplex.
///   Dual:   dual phase 1 if needed, dual phase 2 (pricing: DualPricing), primal clean-up.
///   Primal: primal phase 1 (sum of infeasibilities, lp/primal_phase1.hpp), then primal phase 2
///           (lp/primal_simplex.hpp). Its iterations need no dual steepest edge FTRAN, which on
///           large staircase LPs (the detection LPs of discrimination/ at hundreds of steps)
///           costs a third of a dual iteration; on most other LPs the dual is faster.
enum class Algorithm { Dual, Primal };
/// The start of a cold dual simplex (lp/superbasic_push.hpp): every column at a bound (Off), the
/// columns without cost whose bounds hold 0 at 0 when that is far less infeasible (Auto), or
/// always (Always).
enum class SuperbasicStart { Off, Auto, Always };
/// Whether that start may put a column without cost with these bounds at 0: 0 strictly inside
/// its box, and not a free column (those start at 0 anyway).
inline bool boundsHoldZeroInside(double lower, double upper) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return lower < 0.0 && upper > 0.0 && (lower > -inf || upper < inf);
}

/// How the basis factorization follows the basis changes between refactorizations
/// (lp/basis_factorization.hpp):
///   ForrestTomlin: U is changed in place and one row eta is stored (Forrest & Tomlin 1972);
///                  on staircase LPs its updates are a few entries where a product-form eta
///                  column B^{-1} a_q holds a fifth of m.
///   ProductForm:   one eta column B^{-1} a_q per update (Dantzig & Orchard-Hays 1954).
enum class BasisUpdate { ForrestTomlin, ProductForm };

/// What Options::on_iteration receives after every simplex iteration: a hook to follow a
/// solve's path (teaching, tracing). Variables are numbered as in the LP the simplex works on
/// (lp/simplex_state.hpp): v < n is column v, n + i the logical s_i = -(A x)_i of row i; with
/// the presolve off these are the model's columns and rows. Values are those of that LP: scaled
/// unless Options::scale is off, in minimisation form (a maximisation's objective negated).
struct IterationInfo {
  enum class Method { DualPhase1, DualPhase2, PrimalPhase1, PrimalPhase2 };
  Method method = Method::DualPhase2;
  std::int64_t iteration = 0;  ///< iterations of the solve so far, this one included
  int entering = -1;           ///< the variable that entered the basis (or flipped its bound)
  int leaving = -1;            ///< the variable that left the basis; -1 for a bound flip
  double step = 0.0;           ///< the primal step: the change of the entering variable
  /// c^T x + offset with the working costs (cost perturbation and shifts included; in dual
  /// phase 1 the x of its auxiliary bounds): in exact arithmetic it does not decrease over a dual
  /// phase 2 and does not increase over a primal phase 2.
  double objective = 0.0;
  double primal_infeasibility = 0.0;  ///< sum of the bound violations of the basic variables
};

struct Options {
  // Tolerances (on the scaled problem).
  double primal_feasibility_tol = 1e-7;  ///< |bound violation| allowed for a basic variable
  double dual_feasibility_tol = 1e-7;    ///< reduced-cost sign violation allowed
  double pivot_tol = 1e-7;               ///< smallest |alpha| accepted as a pivot
  /// The dual simplex refuses a pivot |alpha_rq| below this times max_i |alpha_iq| (the entering
  /// column's largest entry): such a basis change multiplies x_B's changes by the ratio, as a
  /// small pivot does in an LU. Row r then waits until the next factorization (dual_simplex.hpp).
  double relative_pivot_tol = 1e-5;
  double harris_relax = 0.5;             ///< Harris pass 1 bound relaxation, times the feasibility tol
  double zero_tol = 1e-12;               ///< entries below this are treated as zero in work vectors
  double gap_target = 1e-9;    ///< relative duality gap above which an optimum is polished
  double polish_factor = 1e-2; ///< the polish runs with the tolerances times this factor
  /// "Infeasible" is reported only if the Farkas certificate's relative margin on the unscaled
  /// LP exceeds this (lp/farkas_check.hpp; the certificate checker's default too).
  double farkas_margin = 1e-9;
  /// "Unbounded" is reported only if, on the unscaled LP, the point's relative bound violation
  /// is at most primal_feasibility_tol and the ray's relative defect at most ray_defect_tol and
  /// its relative descent below -ray_descent_tol (lp/primal_ray_check.hpp; the checker allows a
  /// defect of 1e-6 and asks the same descent).
  double ray_defect_tol = 1e-9;
  double ray_descent_tol = 1e-6;

  // Limits.
  double time_limit = std::numeric_limits<double>::infinity();  ///< seconds
  std::int64_t iteration_limit = std::numeric_limits<std::int64_t>::max();
  /// When set and true, the solve stops at the next check with Status::Interrupted (a SIGINT
  /// handler sets it). Checked where the time limit is.
  const std::atomic<bool>* interrupt = nullptr;
  /// When set, called after every dual and primal simplex iteration (lp/iteration_report.hpp);
  /// unset, an iteration pays one test of an empty std::function.
  std::function<void(const IterationInfo&)> on_iteration;

  // Algorithmic choices.
  DualPricing pricing = DualPricing::SteepestEdge;
  bool scale = true;          ///< geometric-mean scaling then equilibration
  bool presolve = true;       ///< removes singletons, empty and fixed parts (not used for warm starts)
  bool perturb_costs = true;  ///< cost perturbation against dual degeneracy, removed at the end
  Algorithm algorithm = Algorithm::Dual;  ///< of cold starts; see Algorithm
  /// Cold starts of the dual simplex may put the nonbasic structurals without cost whose bounds
  /// hold 0 at 0, and push them to a vertex at the end (lp/superbasic_push.hpp).
  SuperbasicStart superbasic_start = SuperbasicStart::Auto;
  BasisUpdate basis_update = BasisUpdate::ForrestTomlin;
  int refactor_interval = 100;  ///< most basis updates between fresh factorizations
  /// refactorize once the updates' entries (eta file, or row etas and new U columns) outgrow
  /// the LU this much
  double refactor_eta_ratio = 1.0;
  std::uint64_t seed = 1;       ///< for the perturbation
};

}  // namespace discern::lp
