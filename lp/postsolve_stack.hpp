#pragma once
/// \file postsolve_stack.hpp
/// The record of what presolve removed, and how to put it back.
///
/// Presolve (lp/presolve.hpp) pushes one record per reduction, in the order it applies them.
/// Postsolve undoes them in the reverse order, so that when a record is undone, every row and
/// column that was still present when the reduction was made has its final primal value, dual
/// value and basis status already (Andersen & Andersen 1995, sect. 4; Gondzio 1997, sect. 5).
/// Rows not yet restored have y_i = 0 at that moment.
///
/// Invariant while undoing: for every restored column, d_k = c_k - sum_{restored rows r} a_rk y_r
/// with c_k and a_rk the cost and the matrix as they were at that point of presolve (free column
/// singletons change costs, substitutions costs and entries). A record therefore keeps the
/// entries it needs as they were when it was made.
///
/// Basis: every restored row brings exactly one basic variable: its own logical; or the column
/// x_k it constrains (singleton row), which turns basic while the row's logical turns nonbasic;
/// or the column it eliminated (free column singleton, substitution; or the other column of a
/// doubleton equation when the eliminated one sits at a bound); or one of the columns it fixed
/// (forcing row with a nonzero price); or, for a parallel row k whose bound was the active one,
/// the logical of the row i it was joined to. Every other restored column is nonbasic. So the
/// basis of the original has m basic variables, and the basis matrix stays nonsingular: each
/// step borders it with a row and a column whose crossing entry is nonzero and which has no
/// other entry in the other restored part (e.g. [[B, 0], [r, a_ij]]).
#include <utility>
#include <vector>

#include "lp/lp_problem.hpp"
#include "lp/lp_result.hpp"

namespace discern::lp {

/// A primal-dual solution with its basis: c = A^T y + d, row_activity = A x.
struct LpSolution {
  std::vector<double> x, row_activity, y, d;
  Basis basis;
};

/// (row or column index, coefficient) pairs of one line of the matrix.
using LineEntries = std::vector<std::pair<int, double>>;

/// Column x_j eliminated by the equality row i: a_ij x_j + sum_{k != j} a_ik x_k = b gives
/// x_j = (b - sum_k a_ik x_k) / a_ij, which goes into the other rows of x_j (their entries and
/// bounds change) and into the objective (c_k -= c_j a_ik / a_ij). Either x_j is implied free
/// (row i keeps it within its bounds), or row i is a doubleton equation and x_j's bounds
/// became bounds of its other column x_k (`kept`).
struct Substitution {
  int row = -1;
  int eliminated = -1;
  double coef = 0.0, rhs = 0.0;  ///< a_ij and b
  double cost = 0.0;             ///< c_j when it was eliminated
  int kept = -1;                 ///< doubleton equation: x_k; -1 for an implied free x_j
  double coef_kept = 0.0;        ///< a_ik of the doubleton
  /// x_k's lower / upper bound after the reduction came from x_j's (strictly tighter than its
  /// own); fixed_after: they were equal then.
  bool lower_from_eliminated = false, upper_from_eliminated = false, fixed_after = false;
};

/// A column fixed by a forcing row: a_ik (`coef`), its value (the bound that gives the row's
/// extreme activity) and whether that is its lower bound, and its cost then.
struct ForcedColumn {
  int col = -1;
  double coef = 0.0, value = 0.0, cost = 0.0;
  bool at_lower = true;
  bool fixed = false;  ///< l_k = u_k already (either status fits it)
};

class PostsolveStack {
 public:
  /// Row i had no entry left (its bounds contained 0): y_i = 0, its logical basic.
  void emptyRow(int row);
  /// Row i had both bounds infinite, or bounds its activity can never reach (redundant): it
  /// constrains nothing; y_i = 0, its logical basic.
  void freeRow(int row);
  /// Column j left at x_j = value (l = u, no entry left, or a dominated column at its bound):
  /// d_j = c_j - sum_r a_rj y_r over its entries then (`entries`: (row, a_rj)). status: the
  /// status it takes (AtLower / AtUpper), or Basic for "the one the sign of d_j fits" (l = u).
  void fixedColumn(int col, double value, double cost, BasisStatus status,
                   const LineEntries& entries);
  /// Row i had the single entry coef * x_k and became the bounds of x_k:
  ///   rl <= coef x_k <= ru   ->   x_k in [rl/coef, ru/coef] (ends swapped if coef < 0).
  /// lower_from_row / upper_from_row: the row gave x_k's new lower / upper bound (it was
  /// tighter than the old one). fixed_after: x_k's bounds were equal after the tightening.
  /// `column`: x_k's other entries then (for the Farkas row).
  void singletonRow(int row, int col, double coef, bool lower_from_row, bool upper_from_row,
                    bool fixed_after, const LineEntries& column);

  /// Column j was free (or implied free) and had the single entry coef in row i (rl <= coef x_j
  /// + sum_k a_ik x_k <= ru). With s = coef x_j + sum_k a_ik x_k, x_j = (s - sum_k a_ik x_k) /
  /// coef is free to meet any s, so the objective term c_j x_j = y s - sum_k y a_ik x_k with y =
  /// c_j / coef: the row and x_j go, c_k -= y a_ik, and s is fixed at the row bound y prefers
  /// (s_value; s_at_lower says which). `others` are the other (k, a_ik) of the row at that moment.
  /// (Their d_k need no change on undo: c_k goes back up by a_ik y_i as row i adds its a_ik y_i.)
  void freeColumnSingleton(int row, int col, double coef, double dual, double s_value,
                           bool s_at_lower, const LineEntries& others);

  /// Row `removed` was parallel to row `kept`, a_removed = lambda a_kept over the columns then
  /// present, and its bounds divided by lambda joined kept's. lower_from_removed /
  /// upper_from_removed: the joined lower / upper bound was the removed row's (strictly
  /// tighter); fixed_after: the joined bounds were equal.
  void parallelRow(int kept, int removed, double lambda, bool lower_from_removed,
                   bool upper_from_removed, bool fixed_after);

  /// A substitution (see Substitution) with the other entries then of row i (`row`: (k, a_ik)),
  /// of x_j (`column`: (r, a_rj)) and, for a doubleton equation, of x_k (`kept_column`).
  void substitution(const Substitution& s, const LineEntries& row, const LineEntries& column,
                    const LineEntries& kept_column);

  /// Row i could only be met with every column at the bound of its extreme activity (the
  /// least one when `row_at_upper`: L_i = ru_i; else the largest: U_i = rl_i): the columns were
  /// fixed there and the row removed. `columns[t]` is fixed column t with its other entries
  /// `entries[t]` then.
  void forcingRow(int row, bool row_at_upper, const std::vector<ForcedColumn>& columns,
                  const std::vector<LineEntries>& entries);

  /// Undoes every reduction, last first, on `sol`, which is sized for the original problem and
  /// holds the reduced problem's values at the kept rows and columns (0 elsewhere).
  /// Leaves sol.row_activity alone (compute it as A x afterwards).
  void undo(LpSolution& sol) const;

  /// Undoes every reduction on a Farkas row `y` (sized for the original problem, the reduced
  /// LP's multipliers at the kept rows, 0 elsewhere): a proof of infeasibility of the reduced
  /// LP becomes one of the original (lp/farkas_check.hpp; the caller tests it there). With
  /// z = A^T y over the rows restored so far, the reduced proof bounds z^T x by the reduced
  /// column and row bounds; where one of those came from a removed row, that row takes the
  /// multiplier that puts the bound back:
  ///   - singleton row i on x_k whose bound z_k uses (upper for z_k > 0, lower for z_k < 0)
  ///     came from the row: y_i = -z_k / a_ik, so that x_k's term leaves z and the row's
  ///     bound rl_i or ru_i (by the sign of y_i) brings the same amount into the row side;
  ///   - parallel row k whose bound the joined row's y_i uses (lower for y_i > 0): y_k =
  ///     y_i / lambda, y_i = 0 (a_k y_k = a_i y_i, and k's bound divided by lambda is the one
  ///     used);
  ///   - substitution: y_i = -z_j / a_ij (x_j leaves z), or, for a doubleton equation whose
  ///     bound of x_k that z_k uses came from x_j, y_i = -z_k / a_ik (x_k leaves z and x_j's
  ///     bound is used);
  ///   - forcing row: the multiplier of the sign the row's active bound allows that makes
  ///     every fixed column's z_k select the bound it was fixed at;
  ///   - every other removed row: y = 0 (fixed columns keep their exact value in the original,
  ///     empty and free rows add nothing, a free column singleton's row is not needed).
  /// A dominated column fixed at a bound keeps the proof when z_j selects that bound, which
  /// the sign conditions of its reduction give for the rows of one-sided bounds.
  void undoFarkas(std::vector<double>& y) const;

  std::size_t size() const { return records_.size(); }
  void clear() {
    records_.clear();
    entries_.clear();
    substitutions_.clear();
    forced_.clear();
  }

 private:
  enum class Kind {
    EmptyRow,
    FreeRow,
    FixedColumn,
    SingletonRow,
    FreeColumnSingleton,
    ParallelRow,
    Substitution,
    ForcingRow
  };
  struct Record {
    Kind kind = Kind::EmptyRow;
    int row = -1;
    int col = -1;        ///< the column; for a parallel row: the removed row
    double value = 0.0;  ///< column value (fixed column), coefficient or lambda (rows)
    double cost = 0.0;   ///< fixed column: its cost when it was removed
    BasisStatus status = BasisStatus::Basic;
    bool lower_from_row = false;  ///< singleton row: x_k's lower bound; parallel: from removed
    bool upper_from_row = false;
    bool fixed_after = false;
    double dual = 0.0;    ///< free column singleton: y_i = c_j / coef
    double s_value = 0.0; ///< free column singleton: the row activity it was fixed at
    bool s_at_lower = false;  ///< free column singleton: s_value is the row's lower bound
    bool row_at_upper = false;  ///< forcing row: its active bound is the upper one
    int first = 0, last = 0;  ///< its entries in entries_ (or forced columns in forced_)
    int other = 0;            ///< substitution: its index in substitutions_
  };
  struct Forced {
    ForcedColumn column;
    int first = 0, last = 0;  ///< its entries in entries_
  };
  /// A substitution's record: its data and its three lists of entries in entries_.
  struct Substituted {
    Substitution s;
    int row_first = 0, row_last = 0, column_first = 0, column_last = 0, kept_first = 0,
        kept_last = 0;
  };
  /// Appends entries to entries_; returns their first index.
  int store(const LineEntries& entries);
  /// sum_t a_t y_{r_t} over entries_[first, last).
  double dot(int first, int last, const std::vector<double>& y) const;
  /// Appends the record with its entries.
  void push(Record r, const LineEntries& entries);
  void undoFixedColumn(const Record& r, LpSolution& sol) const;
  void undoSingletonRow(const Record& r, LpSolution& sol) const;
  void undoFreeColumnSingleton(const Record& r, LpSolution& sol) const;
  void undoParallelRow(const Record& r, LpSolution& sol) const;
  void undoSubstitution(const Record& r, LpSolution& sol) const;
  void undoForcingRow(const Record& r, LpSolution& sol) const;
  void undoSubstitutionFarkas(const Record& r, std::vector<double>& y) const;
  /// The forcing row's multiplier: with v_t = d_t^0 (or -z_t for a Farkas row) of each column
  /// not fixed before, the y_i of the allowed sign nearest 0 with v_t - a_it y_i of the sign
  /// the column's bound needs; `attained` gets the column that sets it (-1 for y_i = 0).
  double forcingMultiplier(const Record& r, const std::vector<double>& v, int& attained) const;

  std::vector<Record> records_;
  LineEntries entries_;
  std::vector<Substituted> substitutions_;
  std::vector<Forced> forced_;
};

}  // namespace discern::lp
