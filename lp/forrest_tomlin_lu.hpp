#pragma once
/// \file forrest_tomlin_lu.hpp
/// The LU factors of the simplex basis with Forrest-Tomlin updates (Forrest & Tomlin 1972;
/// Suhl & Suhl 1993; HiGHS' HFactor "FT" update): after an exchange, U is changed in place and
/// a row eta is added, instead of appending B^{-1} a_q to a product-form eta file.
///
/// Start: one KLU factorization (lp/klu_factors.hpp names its parts), in pivot space
///     P B Q = L~ U~ + F~   (row scaling folded in),
/// with L~, U~ block diagonal (KLU's blocks of the block triangular form) and F~ strictly block
/// upper. Folding F~ into U gives one triangular pair,
///     P B Q = L U,   L = L~ (unit lower, block diagonal),   U = U~ + L~^{-1} F~ (upper).
/// Pivot k eliminates row P(k) of B in the column of basis position Q(k); both stay with pivot
/// k through all updates. Only U's columns, its pivot order and the row etas change.
///
/// Update (position Q(p) leaves, a_q enters). The spike s = R_t ... R_1 L^{-1} (P a_q) is kept
/// by the FTRAN of a_q. Column p of U becomes s; row and column p move to the end of the pivot
/// order. The old row p of U (entries u_pj right of the diagonal) is then eliminated by the rows
/// of U after p:
///     r^T U_(after p) = u_p,(after p),   found as   r = -u_pp (U^{-T} e_p) off p,
///     U_new(p, p) = s_p - r^T s,          R_{t+1} = I - e_p r^T,
/// so that  P B_new Q = L R_1^{-1} ... R_{t+1}^{-1} U_new. The new pivot must equal alpha_p u_pp
/// (det B_new / det B = alpha_p); a disagreement means lost accuracy and the update is refused.
///   FTRAN  x = B^{-1} b:  y = L^{-1} P b;  y_{p_i} -= r_i^T y  for i = 1..t;  z = U^{-1} y.
///   BTRAN  y = B^{-T} c:  w = U^{-T} Q^T c;  w -= r_i w_{p_i}  for i = t..1;  y = P^T L^{-T} w.
/// U is held twice, by column (FTRAN) and by row (BTRAN and the update), in pools that grow at
/// the end: a replaced column is appended anew, a full row moves to the end with more room.
/// Entries of the deleted row p are zeroed in the column pool (and skipped).
///
/// Hyper-sparse solves (Gilbert & Peierls 1988; Hall & McKinnon 2005): each triangular stage
/// on a sparse vector first finds the pivots its nonzeros reach (depth-first search in the
/// graph of the factor's columns or rows) and works on those alone, in topological order.
///
/// \code
///   ForrestTomlinLu lu;
///   lu.extract(symbolic, numeric, &common);   // after klu_factor
///   lu.ftran(column, true, true);             // column := B^{-1} a_q, spike kept
///   lu.update(r, column.value[r], 1e-14);     // basis position r now holds a_q
///   lu.btran(row, true);                      // row := B^{-T} row
/// \endcode
#include <vector>

#include "lp/depth_first_reach.hpp"
#include "lp/scattered_vector.hpp"
#include "lp/triangular_factors.hpp"

namespace discern::lp {

class ForrestTomlinLu {
 public:
  enum class Extract { Ok, KluFailed, TooDense };
  /// Copies and folds the factors of klu_factor's result (klu_symbolic*, klu_numeric*,
  /// klu_common*); `column_map` (or null) names the basis position of each column KLU factored.
  /// The fold L~^{-1} F~ fills in where F meets large diagonal blocks (up to several times the
  /// entries of U~ + F~ on multicommodity flow bases). It stops with TooDense once U holds more
  /// than kFoldGrowth times the entries of U~ + F~ (diagonal included), and the caller takes
  /// the product form for this factorization.
  Extract extract(void* symbolic, void* numeric, void* common, const int* column_map = nullptr);
  /// Copies factors P B Q = L U given in pivot space (lp/markowitz_lu.hpp makes them);
  /// `column_map` (or null) names the basis position of each column of B.
  void load(const TriangularFactors& factors, const int* column_map = nullptr);

  int size() const { return n_; }
  int rowOfPivot(int k) const { return row_of_pivot_[k]; }
  int positionOfPivot(int k) const { return position_of_pivot_[k]; }

  /// x := B^{-1} x (indexed by rows of B on entry, by basis positions on return). With
  /// `keep_spike` the partially solved vector is kept for the next update().
  void ftran(ScatteredVector& x, bool hyper_sparse, bool keep_spike);
  void ftran(std::vector<double>& x, bool keep_spike);
  /// x_t := B^{-1} x_t for `count` (2 or 3) vectors in one plain pass over L, the row etas and
  /// U, for right-hand sides whose results are dense (every entry of the factors is read once
  /// for all of them); the spike of xs[0] is kept when `keep_spike`. The results list their
  /// nonzeros.
  void ftranDense(ScatteredVector* const* xs, int count, bool keep_spike);
  /// y := B^{-T} y (indexed by basis positions on entry, by rows of B on return).
  void btran(ScatteredVector& y, bool hyper_sparse) const;
  void btran(std::vector<double>& y) const;

  /// Replaces the column of basis position `position` by the column of the last kept spike.
  /// `alpha` is (B^{-1} a_q)_position; spike entries below drop * max|spike| are not stored.
  /// Returns false (nothing changed) without a kept spike or when the new pivot disagrees
  /// with alpha * u_pp.
  bool update(int position, double alpha, double drop);

  int updates() const { return static_cast<int>(eta_pivot_.size()); }
  /// Entries stored by the updates since extract() (row etas and new columns of U).
  long updateNonzeros() const { return update_nonzeros_; }
  /// Entries of the factors the solves have visited so far (a deterministic clock of their
  /// work: HiGHS's "synthetic clock").
  long solveWork() const { return solve_work_; }

  /// A right-hand side denser than this fraction of m takes the plain loops.
  static constexpr double kDenseInputFraction = 0.1;
  /// The search gives up, and the plain loop runs, once it reaches this fraction of the pivots.
  static constexpr double kDenseReachFraction = 0.25;
  /// Largest relative difference between the new pivot s_p - r^T s and alpha_p u_pp.
  static constexpr double kPivotAgreement = 1e-7;
  /// Largest growth of U's off-diagonal entries by the fold of F (see extract()).
  static constexpr double kFoldGrowth = 1.2;

 private:
  /// A graph (or triangular factor) on the pivots: node k points to index[start[k] ..
  /// start[k] + len[k]); entries whose value is 0 (deleted) are skipped.
  struct Graph {
    const int* start;
    const int* len;
    const int* index;
    const double* value;
  };
  Graph lColumns() const { return {l_col_start_.data(), l_col_len_.data(), l_col_index_.data(), l_col_value_.data()}; }
  Graph lRows() const { return {l_row_start_.data(), l_row_len_.data(), l_row_index_.data(), l_row_value_.data()}; }
  Graph uColumns() const { return {u_col_start_.data(), u_col_len_.data(), u_col_index_.data(), u_col_value_.data()}; }
  Graph uRows() const { return {u_row_start_.data(), u_row_len_.data(), u_row_index_.data(), u_row_value_.data()}; }

  /// The pivots reached from the listed ones (lp/depth_first_reach.hpp), in topological order
  /// in search_.reach[top..n); returns top, or -1 (marks cleared) once more than max_nodes are
  /// reached.
  int reach(const Graph& g, const std::vector<int>& seeds, int max_nodes) const;

  static long spread(double* v, const Graph& g, int k, const double* inverse);
  /// One triangular stage: `step(k)` on the reach of w's entries in g (topological order), or
  /// `plain(step)` over all pivots when the search does not pay (see the .cpp).
  template <class Step, class Plain>
  void stage(ScatteredVector& w, bool& listed, bool sparse, const Graph& g, int max_reach,
             Step step, Plain plain) const;
  // The four triangular stages on the pivot-space vector w (see the file comment), each
  // hyper-sparse when `sparse` and the reach is small, else by the plain loop (w unlisted).
  void solveL(ScatteredVector& w, bool& listed, bool sparse) const;
  void solveU(ScatteredVector& w, bool& listed, bool sparse) const;
  void solveUTransposed(ScatteredVector& w, bool& listed, bool sparse) const;
  void solveLTransposed(ScatteredVector& w, bool& listed, bool sparse) const;
  void applyRowEtas(ScatteredVector& w, bool listed) const;
  void applyRowEtasTransposed(ScatteredVector& w, bool listed) const;

  /// The pivot maps (row of B and basis position of each pivot, and back) and the scratch.
  void setPivots(int n, const std::vector<int>& row_of_pivot,
                 const std::vector<int>& column_of_pivot, const int* column_map);
  /// L's row copy and nonempty lists from its columns; U's inverse diagonal, row copy and
  /// orders from its columns, and no updates yet.
  void finishL();
  void finishU();
  /// ftranDense for K vectors held interleaved in multi_ (entry k of vector t at k * K + t).
  template <int K>
  void ftranInterleaved(ScatteredVector* const* xs, bool keep_spike);
  void appendToRow(int i, int column, double value, int column_slot);
  void removeFromRow(int i, int column_slot);

  int n_ = 0;
  std::vector<int> row_of_pivot_, position_of_pivot_, pivot_of_row_, pivot_of_position_;
  // L (strict lower part), by column and by row, static.
  std::vector<int> l_col_start_, l_col_len_, l_col_index_;
  std::vector<double> l_col_value_;
  std::vector<int> l_row_start_, l_row_len_, l_row_index_;
  std::vector<double> l_row_value_;
  /// The pivots with L entries in their column (row), ascending: the plain loops visit these.
  std::vector<int> l_nonempty_columns_, l_nonempty_rows_;
  // U (off-diagonal part), by column: pools that grow at the end.
  std::vector<int> u_col_start_, u_col_len_, u_col_index_;
  std::vector<double> u_col_value_;
  // U by row: each row has room for u_row_capacity_ entries; an entry also names its place in
  // the column pool (u_row_slot_), so deleting a row zeroes its column entries directly.
  std::vector<int> u_row_start_, u_row_len_, u_row_capacity_, u_row_index_, u_row_slot_;
  std::vector<double> u_row_value_;
  std::vector<double> u_diagonal_, u_inverse_;
  /// The pivot order of U (deleted places hold -1), and each pivot's place in it.
  std::vector<int> order_, place_in_order_;
  /// The pivots with off-diagonal entries in their U column, in pivot order (deleted places
  /// hold -1), and each one's place there (-1 if none): the plain U solve spreads only these,
  /// and divides the rest (a third of the pivots or fewer on staircase LPs) by their diagonal
  /// in one pass by u_inverse_if_empty_ (u_kk^{-1} for an empty column, else 1).
  std::vector<int> spreading_order_, place_in_spreading_;
  std::vector<double> u_inverse_if_empty_;
  // Row etas R_i = I - e_{p_i} r_i^T.
  std::vector<int> eta_pivot_, eta_start_{0}, eta_index_;
  std::vector<double> eta_value_;
  long update_nonzeros_ = 0;
  mutable long solve_work_ = 0;

  ScatteredVector spike_;
  bool spike_valid_ = false;
  // Scratch (all zero / unmarked between calls).
  mutable ScatteredVector w_, scratch_;
  std::vector<double> multi_;  ///< ftranDense's vectors, interleaved
  mutable ReachScratch search_;
};

}  // namespace discern::lp
