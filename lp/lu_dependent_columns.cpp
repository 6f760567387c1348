/// \file lu_dependent_columns.cpp
/// Rank-revealing left-looking LU (see lu_dependent_columns.hpp).
#include "lp/lu_dependent_columns.hpp"

#include <algorithm>
#include <cmath>

namespace discern::lp {

DependentColumns findDependentColumns(int m, const int* start, const int* index,
                                      const double* value, const std::vector<int>& order,
                                      double singular_tol) {
  // Row scaling R^{-1} B with R = diag(max_j |b_ij|), as KLU's default (scale = 2).
  std::vector<double> row_scale(m, 0.0);
  for (int t = 0; t < start[m]; ++t) {
    row_scale[index[t]] = std::max(row_scale[index[t]], std::abs(value[t]));
  }
  for (double& s : row_scale) s = s > 0.0 ? 1.0 / s : 1.0;

  // L, column by column in pivot order: l_start[p]..l_start[p+1] (rows, multipliers).
  std::vector<int> pivot_row;  // pivot_row[p] = row of pivot step p
  std::vector<int> l_start{0}, l_index;
  std::vector<double> l_value;
  std::vector<char> pivotal(m, 0);
  std::vector<double> x(m, 0.0);  // dense work vector, zero between columns
  std::vector<char> touched(m, 0);
  std::vector<int> pattern;  // rows with touched[i]

  DependentColumns out;
  for (int j : order) {
    // Scatter x = R^{-1} B(:, j).
    double col_max = 0.0;
    for (int t = start[j]; t < start[j + 1]; ++t) {
      const int i = index[t];
      x[i] = value[t] * row_scale[i];
      col_max = std::max(col_max, std::abs(x[i]));
      if (!touched[i]) touched[i] = 1, pattern.push_back(i);
    }
    // Forward substitution with the unit lower triangular L so far (in pivot order, so every
    // x at a pivot row is final when its L column is applied).
    const int steps = static_cast<int>(pivot_row.size());
    for (int p = 0; p < steps; ++p) {
      const double xr = x[pivot_row[p]];
      if (xr == 0.0) continue;
      for (int t = l_start[p]; t < l_start[p + 1]; ++t) {
        const int i = l_index[t];
        if (!touched[i]) touched[i] = 1, pattern.push_back(i);
        x[i] -= l_value[t] * xr;
      }
    }
    // Partial pivoting among the rows without a pivot yet.
    int piv = -1;
    double piv_abs = 0.0;
    for (int i : pattern) {
      if (!pivotal[i] && std::abs(x[i]) > piv_abs) piv = i, piv_abs = std::abs(x[i]);
    }
    if (piv < 0 || !(piv_abs > singular_tol * col_max)) {
      out.columns.push_back(j);  // dependent: no pivot, no L column
    } else {
      pivotal[piv] = 1;
      pivot_row.push_back(piv);
      const double pv = x[piv];
      for (int i : pattern) {
        if (!pivotal[i] && x[i] != 0.0) {
          l_index.push_back(i);
          l_value.push_back(x[i] / pv);
        }
      }
      l_start.push_back(static_cast<int>(l_index.size()));
    }
    for (int i : pattern) x[i] = 0.0, touched[i] = 0;
    pattern.clear();
  }
  for (int i = 0; i < m; ++i) {
    if (!pivotal[i]) out.rows.push_back(i);
  }
  return out;
}

}  // namespace discern::lp
