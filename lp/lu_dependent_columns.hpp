#pragma once
/// \file lu_dependent_columns.hpp
/// Which columns of a singular basis are dependent, and which rows their logicals should cover.
///
/// Used by BasisFactorization::factorize() only when KLU reports tiny pivots. KLU gives every
/// column a pivot row, also a dependent one (dividing by ~0), which spoils later columns; this
/// pass instead skips a dependent column entirely, so the rows left without a pivot at the end are
/// exactly the ones the independent columns do not need.
#include <vector>

namespace discern::lp {

struct DependentColumns {
  std::vector<int> columns;  ///< columns of B found dependent on the ones eliminated before them
  std::vector<int> rows;     ///< as many rows, not pivot rows of any independent column
};

/// Left-looking LU with partial pivoting (Gilbert & Peierls 1988, with a dense work vector) of
/// the m x m CSC matrix B, rows scaled by their largest |entry|, columns taken in `order`. The
/// column at step k is reduced by the L columns so far, x = L_k^{-1} B(:, j); if
///     max_{i not pivotal} |x_i| <= singular_tol * max_i |B(i, j)|
/// the column is dependent and gets no pivot, else the largest |x_i| is its pivot. With columns G
/// independent (pivot rows P_1) and the rest D, the matrix [B(:, G), I(:, rows)] is, in row order
/// (P_1, rows), block lower triangular [[B(P_1, G), 0], [B(rows, G), I]]: nonsingular.
/// Cost O(m^2 + flops); meant for the rare singular case, not for every factorization.
DependentColumns findDependentColumns(int m, const int* start, const int* index,
                                      const double* value, const std::vector<int>& order,
                                      double singular_tol);

}  // namespace discern::lp
