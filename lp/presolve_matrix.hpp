#pragma once
/// \file presolve_matrix.hpp
/// The constraint matrix while presolve reduces it: every entry sits in a pool and is linked
/// into the list of its row and the list of its column (doubly), so that removing an entry,
/// adding one (the fill of a substitution) and walking a row or a column cost O(1) per entry
/// (the dynamic storage of HiGHS' presolve and of Andersen & Andersen 1995, sect. 5).
///
/// \code
///   PresolveMatrix a(problem.a);
///   for (int e = a.rowFirst(i); e >= 0; e = a.rowNext(e)) { a.column(e); a.value(e); }
///   a.remove(a.find(i, j));
///   a.add(i, k, 2.5);
///   core::SparseMatrix reduced = a.extract(kept_rows, kept_columns);
/// \endcode
#include <utility>
#include <vector>

#include "core/sparse_matrix.hpp"

namespace discern::lp {

class PresolveMatrix {
 public:
  explicit PresolveMatrix(const core::SparseMatrix& a);

  int numRows() const { return static_cast<int>(row_first_.size()); }
  int numCols() const { return static_cast<int>(col_first_.size()); }
  int rowLength(int i) const { return row_len_[i]; }
  int columnLength(int j) const { return col_len_[j]; }

  /// The entries of a line: for (int e = rowFirst(i); e >= 0; e = rowNext(e)). An entry may be
  /// removed while its own line is walked if the next one was read first.
  int rowFirst(int i) const { return row_first_[i]; }
  int rowNext(int e) const { return row_next_[e]; }
  int columnFirst(int j) const { return col_first_[j]; }
  int columnNext(int e) const { return col_next_[e]; }
  int row(int e) const { return row_[e]; }
  int column(int e) const { return col_[e]; }
  double value(int e) const { return value_[e]; }
  void setValue(int e, double v) { value_[e] = v; }

  /// The entry (i, j), or -1 (walks the shorter of the two lines).
  int find(int i, int j) const;
  void remove(int e);
  /// A new entry (i, j) with value v; (i, j) must not hold one.
  void add(int i, int j, double v);
  /// Removes every entry of row i (column j).
  void clearRow(int i);
  void clearColumn(int j);
  /// The entries (column, value) of row i and (row, value) of column j.
  std::vector<std::pair<int, double>> rowEntries(int i) const;
  std::vector<std::pair<int, double>> columnEntries(int j) const;

  /// The submatrix of the given rows and columns (in their order), by columns.
  core::SparseMatrix extract(const std::vector<int>& rows, const std::vector<int>& columns) const;

 private:
  std::vector<int> row_, col_;
  std::vector<double> value_;
  std::vector<int> row_prev_, row_next_, col_prev_, col_next_;
  std::vector<int> row_first_, col_first_, row_len_, col_len_;
  std::vector<int> free_;  ///< pool slots of removed entries, reused by add()
};

}  // namespace discern::lp
