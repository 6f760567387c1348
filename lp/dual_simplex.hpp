#pragma once
/// \file dual_simplex.hpp
/// The bounded dual simplex method (phase 2), and its phase 1 by the auxiliary problem.
///
/// One iteration (Koberstein 2005, Alg. 7; HiGHS HEkkDual):
///   CHUZR  pick a primal infeasible basic variable r by dual steepest edge (or Devex) pricing;
///   BTRAN  rho_r = B^{-T} e_r;
///   PRICE  alpha_r = rho_r^T [A I] over the nonbasic variables;
///   CHUZC  bound flipping ratio test with Harris' tolerance picks the entering q;
///   FTRAN  alpha_q = B^{-1} a_q and, in the same pass, tau = B^{-1} rho_r for DSE (a second FTRAN
///          for the flipped bounds);
///   update the duals, the primal values, the edge weights and the factorization.
///
/// The ratio test picks alpha_rq by its size in row r; in its column it can still be tiny, and
/// then the primal step delta / alpha_rq moves x_B by delta * alpha_iq / alpha_rq: on the hull
/// detection LPs of discrimination/ (zero costs, every ratio tied at 0) a run of such pivots drove
/// |x_B| past 1e7 and never finished. A pivot below Options::relative_pivot_tol times the
/// column's largest entry is refused and its row set aside until the next factorization, as
/// HiGHS sets aside the rows of bad basis changes (its "taboo" rows); at most 10 per
/// factorization, and when every infeasible row has been set aside the pivots are taken as they
/// come until then.
///
/// Phase 1 (Koberstein Sec. 4.4, after Fourer 1994): solve the auxiliary problem with the same
/// phase 2, where every variable gets a small box (boxed and fixed: [0,0]; lower bound only:
/// [0,1]; upper only: [-1,0]; free: [-1000,1000]). In it every basis is dual feasible after bound
/// flips; its optimum is 0 exactly when the original problem is dual feasible, and then the final
/// basis is dual feasible for the original bounds.
#include <chrono>
#include <cstdint>
#include <vector>

#include "lp/basis_cycle_detector.hpp"
#include "lp/bound_flipping_ratio.hpp"
#include "lp/lp_options.hpp"
#include "lp/simplex_state.hpp"

namespace discern::lp {

/// Cycling: the run came back to a basis it had visited several times (in floating point,
/// lp/basis_cycle_detector.hpp); the callers treat it as numerical trouble unless they have a
/// better answer to fall back on.
enum class SimplexOutcome { Optimal, Infeasible, Unbounded, IterationLimit, TimeLimit, Interrupted,
                            NumericalTrouble, Cycling };

/// The outcomes that stop a solve at a limit (not a verdict).
inline bool isLimit(SimplexOutcome o) {
  return o == SimplexOutcome::IterationLimit || o == SimplexOutcome::TimeLimit ||
         o == SimplexOutcome::Interrupted;
}

/// Clock and iteration budget shared by all phases of one solve.
struct SolveBudget {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double time_limit = 0.0;
  std::int64_t iteration_limit = 0;
  std::int64_t iterations = 0;
  const std::atomic<bool>* interrupt = nullptr;
  bool interrupted() const { return interrupt && interrupt->load(std::memory_order_relaxed); }
  /// The limit outcome due now, if any (checked every 32 iterations: the clock is not free).
  bool limitReached(SimplexOutcome& why) const {
    if ((iterations & 31) != 0) return false;
    if (interrupted()) { why = SimplexOutcome::Interrupted; return true; }
    if (elapsed() > time_limit) { why = SimplexOutcome::TimeLimit; return true; }
    return false;
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

class DualSimplex {
 public:
  DualSimplex(SimplexState& state, const Options& options, SolveBudget& budget);

  /// Phase 2 from the current basis. Requires dual feasibility up to bound flips of boxed
  /// variables (non-boxed dual infeasibilities are removed by cost shifting).
  SimplexOutcome runPhase2();
  /// Phase 1: returns Optimal when the basis is now dual feasible for the original bounds,
  /// Unbounded when the problem is dual infeasible (so the primal is infeasible or unbounded).
  SimplexOutcome runPhase1();

  /// After runPhase2 returned Infeasible: row multipliers y (Farkas) of the scaled problem with
  /// lower(y) > upper(A^T y) (see lp_result.hpp).
  std::vector<double> farkasRow() const;

  /// Pivots refused for their size in the entering column (refusePivot), over this object's life.
  std::int64_t refusedPivots() const { return refused_pivots_; }

  /// Forget the edge weights (after a change of basis from outside).
  void resetWeights() { s_.dual_weights.clear(); }

 private:
  int chooseRow();                             // CHUZR
  /// True (and row r set aside) when alpha_rq is below relative_pivot_tol of the column.
  bool refusePivot(int r, double alpha_rq);
  void clearRefusals();
  /// infeasibility_[r] from the value of the variable at basis position r; an infeasible row
  /// joins the candidate list.
  void updateInfeasibility(int r) {
    const int v = s_.basic[r];
    const double tol = opt_.primal_feasibility_tol;
    double e = 0.0;
    if (s_.x[v] < s_.lower[v] - tol) e = s_.lower[v] - s_.x[v];
    else if (s_.x[v] > s_.upper[v] + tol) e = s_.x[v] - s_.upper[v];
    infeasibility_[r] = e * e;
    if (e != 0.0 && !listed_[r]) {
      listed_[r] = 1;
      infeasible_rows_.push_back(r);
    }
  }
  void computeInfeasibilities();
  int chooseColumn(int r, double delta);       // CHUZC (bound flipping ratio test)
  void applyFlips();                           // primal update of flipped bounds
  void updateWeights(int r, double alpha_rq);  // dual steepest edge (Forrest & Goldfarb 1992)
  /// Devex: the reference framework becomes the current basic variables, every weight 1.
  void startDevexFramework();
  /// Devex: the reference weight of pivot row r, computed from the pivot row (its entries over
  /// the nonbasic reference variables, and 1 for the leaving variable if it is one); it
  /// replaces w_r, and a framework more than kDevexWeightRatio off asks for a new framework.
  void checkDevexWeight(int r);
  void refactorAndRecompute();
  void recompute();  ///< duals, bound flips, cost shifts, primal values on the current factors
  void shiftCostsToDualFeasible();

  SimplexState& s_;
  const Options& opt_;
  SolveBudget& budget_;

  std::vector<double>& weights_;  ///< DSE weights ||e_r^T B^{-1}||^2 per basis position (in the state)
  /// Squared primal infeasibility of the basic variable at each position (0 when feasible
  /// within the tolerance), kept current wherever x_B changes: CHUZR then streams over two
  /// arrays by position instead of gathering x, lower and upper through basic[].
  std::vector<double> infeasibility_;
  /// The CHUZR candidates: a superset of the infeasible positions (listed_[r] marks them), so
  /// that CHUZR costs the infeasible rows, not all m (the infeasibility list of HiGHS' CHUZR,
  /// Hall & McKinnon 2005).
  std::vector<int> infeasible_rows_;
  std::vector<char> listed_;
  // The vectors of an iteration are scattered (lp/scattered_vector.hpp): every update loops
  // over their listed entries only (Hall & McKinnon 2005).
  ScatteredVector rho_;          ///< row r of B^{-1}
  SimplexState::PivotRow alpha_row_;  ///< pivot row over the n + m variables
  ScatteredVector column_;       ///< B^{-1} a_q
  ScatteredVector tau_;          ///< B^{-1} rho_r (dual steepest edge), FTRAN'd with column_
  ScatteredVector work_;         ///< scratch of size m
  std::vector<RatioCandidate> candidates_;
  RatioTestResult ratio_;
  std::vector<double> farkas_;
  BasisCycleDetector cycle_;  ///< bases visited by the current phase 2
  std::vector<char> refused_;        ///< rows set aside by refusePivot (per position)
  std::vector<int> refused_rows_;    ///< their list
  int refusals_left_ = 0;  ///< until the next factorization (0 once every infeasible row was set aside)
  std::int64_t refused_pivots_ = 0;
  std::vector<char> devex_reference_;  ///< Devex: variable in the reference framework
  bool new_devex_framework_ = false;   ///< Devex: start a new framework after this iteration
  IterationInfo::Method method_ = IterationInfo::Method::DualPhase2;  ///< for Options::on_iteration
};

}  // namespace discern::lp
