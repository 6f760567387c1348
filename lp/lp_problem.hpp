#pragma once
/// \file lp_problem.hpp
/// The LP as the simplex engine sees it: always a minimisation,
///     min c^T x + offset   s.t.  row_lower <= A x <= row_upper,  col_lower <= x <= col_upper.
/// Scaling and presolve map one LpProblem to another; the solver works on the last one.
#include <vector>

#include "core/model.hpp"
#include "core/sparse_matrix.hpp"

namespace discern::lp {

struct LpProblem {
  core::SparseMatrix a;  ///< rows x cols, CSC
  std::vector<double> cost;
  std::vector<double> col_lower, col_upper;
  std::vector<double> row_lower, row_upper;
  double offset = 0.0;

  int numRows() const { return a.rows; }
  int numCols() const { return a.cols; }

  /// The LP part of a model (integrality and SOS are ignored); a maximisation is negated.
  static LpProblem fromModel(const core::Model& model);
};

}  // namespace discern::lp
