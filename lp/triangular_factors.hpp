#pragma once
/// \file triangular_factors.hpp
/// The LU factors of a square matrix B in pivot space, as a fresh factorization hands them to
/// the Forrest-Tomlin updates (lp/forrest_tomlin_lu.hpp):
///     P B Q = L U,   L unit lower triangular,   U upper triangular,
/// where pivot k eliminated row row_of_pivot[k] of B in its column column_of_pivot[k], so that
/// (P B Q)(k, k') = B(row_of_pivot[k], column_of_pivot[k']). Both factors are held by column,
/// their inner indices are pivots: L's column k lists pivots after k, U's column k pivots
/// before k (the diagonals apart: L's is 1, U's is u_diagonal).
///
/// \code
///   TriangularFactors f;
///   MarkowitzLu lu;
///   lu.factorize(m, start, index, value, MarkowitzOptions{}, f);   // lp/markowitz_lu.hpp
///   ForrestTomlinLu ft;
///   ft.load(f);
/// \endcode
#include <vector>

namespace discern::lp {

struct TriangularFactors {
  int n = 0;
  std::vector<int> row_of_pivot, column_of_pivot;
  std::vector<int> l_start, l_index;  ///< strict lower part by column: size n + 1, entries
  std::vector<double> l_value;
  std::vector<int> u_start, u_index;  ///< strict upper part by column
  std::vector<double> u_value;
  std::vector<double> u_diagonal;

  /// Nonzeros of L and U, diagonals of U included.
  long nonzeros() const { return static_cast<long>(l_index.size() + u_index.size()) + n; }
};

}  // namespace discern::lp
