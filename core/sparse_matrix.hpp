#pragma once
/// \file sparse_matrix.hpp
/// A compressed sparse column (CSC) matrix: the storage the simplex engine works on.
///
/// \code
///   discern::core::SparseMatrix a = discern::core::SparseMatrix::fromTriplets(
///       2, 3, {{0, 0, 1.0}, {1, 2, -2.0}});
///   discern::core::SparseMatrix rows = a.transposed();   // row-wise copy: CSC of A^T
///   for (int k = a.start[2]; k < a.start[3]; ++k) { /* a.index[k], a.value[k] */ }
/// \endcode
#include <vector>

namespace discern::core {

/// One entry (row, col, value) for building a matrix.
struct Triplet {
  int row;
  int col;
  double value;
};

/// Column j holds the entries index[k], value[k] for k in [start[j], start[j+1]).
/// Row indices within a column are sorted and unique; explicit zeros are dropped.
struct SparseMatrix {
  int rows = 0;
  int cols = 0;
  std::vector<int> start{0};
  std::vector<int> index;
  std::vector<double> value;

  /// Builds a CSC matrix; duplicate (row, col) entries are summed, zeros dropped.
  static SparseMatrix fromTriplets(int rows, int cols, std::vector<Triplet> entries);

  int nonzeros() const { return static_cast<int>(index.size()); }
  int columnLength(int j) const { return start[j + 1] - start[j]; }

  /// The transpose, as a CSC matrix: a row-wise copy of this one.
  SparseMatrix transposed() const;

  /// y += alpha * A x (dense vectors, sizes cols and rows).
  void multiplyAdd(const std::vector<double>& x, std::vector<double>& y, double alpha = 1.0) const;
  /// y += alpha * A^T x (dense vectors, sizes rows and cols).
  void transposeMultiplyAdd(const std::vector<double>& x, std::vector<double>& y,
                            double alpha = 1.0) const;
  /// Dot product of column j with a dense vector of size rows.
  double columnDot(int j, const std::vector<double>& x) const;
};

}  // namespace discern::core
