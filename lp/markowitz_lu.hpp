#pragma once
/// \file markowitz_lu.hpp
/// Sparse LU factorization of a simplex basis by Markowitz pivoting with a threshold
/// (Markowitz 1957; Suhl & Suhl 1990, "Computing sparse LU factorizations for large-scale
/// linear programming bases"; Duff, Erisman & Reid, "Direct methods for sparse matrices",
/// ch. 9-10; the approach of HiGHS' HFactor and of BASICLU).
///
/// Right-looking Gaussian elimination on the active submatrix. Each step picks the pivot
/// (p, q) with the smallest Markowitz count (r_p - 1)(c_q - 1) (r, c: entries of the row and the
/// column in the active submatrix) among the entries that pass the threshold test
///     |a_pq| >= pivot_threshold * max_i |a_iq|,
/// then eliminates: L's column gets l_i = a_iq / a_pq, U's row gets a_pj, and the rest of the
/// active submatrix becomes a_ij - l_i a_pj (entries not there before are fill-in).
/// Simplex bases are mostly triangular (logicals, column and row singletons): their Markowitz
/// count is 0, they are taken first and cost no fill and no arithmetic, so only the kernel
/// left after them is truly eliminated.
///
/// The search follows Zlatev (1980): columns and rows are kept in lists by their count; the
/// lists of count 1, 2, ... are searched, columns before rows, and the search stops once
/// search_limit lines have been examined with a pivot found, or when no later line can beat
/// the best count found (every unexamined entry lies in a row and a column of more than c
/// entries after the lists of count c, so its count is at least c^2).
///
/// Fill-in makes the last part of a kernel dense: once the active submatrix holds more than
/// dense_density of its entries as nonzeros, it is copied to a dense array and factored by
/// Gaussian elimination with partial pivoting (|l_ik| <= 1, so the threshold holds), its
/// columns in the order of their counts; the loops then run over contiguous memory, without
/// the searches and the index lists of the sparse steps (the dense switch of BASICLU and of
/// Duff, Erisman & Reid, Sec. 10.7).
///
/// A column of the active submatrix whose largest entry is at most singular_tol times the
/// largest entry of the column of B is (numerically) a combination of the columns pivoted
/// before it: it gets no pivot. factorize() then returns the number of such dependent
/// columns, and the rows no pivot took (as many) name the logicals that replace them:
/// [B(:, pivoted), I(:, unpivoted rows)] is, in the row order (pivot rows, the others),
/// block lower triangular with a unit block, hence nonsingular.
///
/// \code
///   MarkowitzLu lu;
///   TriangularFactors f;
///   if (lu.factorize(m, start, index, value, MarkowitzOptions{}, f) > 0) {
///     // replace the columns lu.dependentColumns()[t] by the unit columns of
///     // lu.unpivotedRows()[t] and factorize again
///   }
/// \endcode
#include <vector>

#include "lp/solve_budget.hpp"
#include "lp/triangular_factors.hpp"

namespace discern::lp {

struct MarkowitzOptions {
  double pivot_threshold = 0.1;  ///< |a_pq| >= this * max_i |a_iq| (Suhl & Suhl use 0.01-0.1)
  int search_limit = 8;          ///< lines examined once a pivot is found (HiGHS: 8)
  double singular_tol = 1e-11;   ///< see the file comment
  double dense_density = 0.3;    ///< the dense switch (file comment)
};

class MarkowitzLu {
 public:
  /// Factors the n x n matrix B given by compressed columns (start has n + 1 entries; exact
  /// zeros are skipped). Writes P B Q = L U to `out` when B is nonsingular and returns 0;
  /// otherwise returns the number of dependent columns and leaves `out` alone. `budget` (or
  /// null) is checked every kPivotsPerCheck pivots; SolveStopped is thrown when it says stop.
  int factorize(int n, const int* start, const int* index, const double* value,
                const MarkowitzOptions& options, TriangularFactors& out,
                const SolveBudget* budget = nullptr);
  static constexpr int kPivotsPerCheck = 256;
  /// After factorize() returned k > 0: the k dependent columns and the k rows left without a
  /// pivot.
  const std::vector<int>& dependentColumns() const { return dependent_columns_; }
  const std::vector<int>& unpivotedRows() const { return unpivoted_rows_; }
  /// Entries the last factorize() visited (loading, elimination, the dense tail): its work in
  /// the unit of ForrestTomlinLu::solveWork.
  long work() const { return work_; }

 private:
  void load(int n, const int* start, const int* index, const double* value);
  /// The next pivot (false when every active column is gone); drops dependent columns met.
  bool choosePivot(int& p, int& q);
  /// Best entry of column q (count c) or row p (count c) by Markowitz count; false when the
  /// line was a dependent column (dropped).
  bool examineColumn(int q, long long& best, int& best_p, int& best_q);
  void examineRow(int p, long long& best, int& best_p, int& best_q);
  void eliminate(int p, int q);
  /// The dense switch: whether it is due, and the dense factorization of what is left.
  bool denseDue() const;
  void eliminateDense();
  void checkBudget() const;
  double columnMax(int j);
  // The entries of the active submatrix are linked both ways: entry t of a column pool knows
  // its slot in its row's pattern (c_slot_) and slot s of a row pattern knows its entry in the
  // column pool (r_entry_), so finding, removing and moving an entry cost O(1).
  void removeFromColumn(int j, int t);
  void removeFromRow(int i, int s);
  /// Appends (i, v) to column j and j to row i, linked; moves a full line to the end of its pool.
  void appendEntry(int j, int i, double v);
  void dropColumn(int j);
  void writeFactors(TriangularFactors& out) const;

  // Lists of the active columns and rows by count (doubly linked, -1 ends).
  struct CountLists {
    std::vector<int> head, next, prev, count_of;
    void reset(int n);
    void link(int line, int count);
    void unlink(int line);
    void relink(int line, int count) { unlink(line); link(line, count); }
  };

  MarkowitzOptions opt_;
  int n_ = 0;
  // Active columns: rows and values in a pool, each column with room to grow.
  std::vector<int> c_start_, c_len_, c_cap_, c_row_, c_slot_;
  std::vector<double> c_val_;
  std::vector<double> col_max_;       ///< cached max |a_ij| of the active column, < 0: unknown
  std::vector<double> original_max_;  ///< max |b_ij| of the column of B
  // Active rows: their column pattern only (values live in the columns).
  std::vector<int> r_start_, r_len_, r_cap_, r_col_, r_entry_;
  CountLists columns_, rows_;
  std::vector<char> column_done_, row_done_;
  // The factors as they are produced: pivot k's row, column, diagonal, L column (rows of B)
  // and U row (columns of B).
  std::vector<int> pivot_row_, pivot_col_;
  std::vector<double> pivot_value_;
  std::vector<int> l_start_, l_row_;
  std::vector<double> l_val_;
  std::vector<int> u_start_, u_col_;
  std::vector<double> u_val_;
  std::vector<int> dependent_columns_, unpivoted_rows_;
  // Scratch of eliminate(): the multiplier of each row of the pivot column, and stamps.
  std::vector<double> multiplier_;
  std::vector<int> in_pivot_column_, seen_;
  int stamp_ = 0;
  long active_nnz_ = 0;        ///< entries of the active submatrix
  long work_ = 0;
  int active_columns_ = 0, active_rows_ = 0;
  std::vector<double> dense_;  ///< the dense tail, by column
  const SolveBudget* budget_ = nullptr;
};

}  // namespace discern::lp
