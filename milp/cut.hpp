#pragma once
/// \file cut.hpp
/// A cutting plane  sum_k values[k] x_{cols[k]} <= upper  over the model's columns, and the
/// measures by which cuts are compared (Achterberg 2007, Sec. 8.9; Wesselmann & Stuhl 2012).
#include <cmath>
#include <vector>

namespace discern::milp {

struct Cut {
  std::vector<int> cols;
  std::vector<double> values;
  double upper;  ///< the cut is  values . x[cols] <= upper
};

/// values . x[cols] - upper: positive when x violates the cut.
inline double cutViolation(const Cut& c, const std::vector<double>& x) {
  double lhs = 0.0;
  for (std::size_t k = 0; k < c.cols.size(); ++k) lhs += c.values[k] * x[c.cols[k]];
  return lhs - c.upper;
}

/// Euclidean norm of the coefficient vector.
inline double cutNorm(const Cut& c) {
  double s = 0.0;
  for (double v : c.values) s += v * v;
  return std::sqrt(s);
}

/// Efficacy: the Euclidean distance of x to the cut's hyperplane, violation / ||values||.
inline double cutEfficacy(const Cut& c, const std::vector<double>& x) {
  const double norm = cutNorm(c);
  return norm > 0.0 ? cutViolation(c, x) / norm : 0.0;
}

}  // namespace discern::milp
