#include "milp/incumbent_check.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace discern::milp {

std::vector<int> sosOrder(const core::SosSet& s) {
  std::vector<int> idx(s.columns.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](int a, int b) { return s.weights[a] < s.weights[b]; });
  std::vector<int> cols(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) cols[k] = s.columns[idx[k]];
  return cols;
}

bool sosSatisfied(core::SosType type, std::span<const int> cols, std::span<const double> x,
                  double zero_tol) {
  int first = -1, last = -1, count = 0;
  for (int k = 0; k < static_cast<int>(cols.size()); ++k) {
    if (std::abs(x[cols[k]]) > zero_tol) {
      if (first < 0) first = k;
      last = k;
      ++count;
    }
  }
  if (type == core::SosType::One) return count <= 1;
  return count <= 2 && (count < 2 || last == first + 1);
}

std::vector<double> polishPoint(const core::Model& model, std::span<const double> x,
                                double sos_zero) {
  std::vector<double> p(x.begin(), x.end());
  for (int j = 0; j < model.numColumns(); ++j)
    if (model.types()[j] == core::VarType::Integer) p[j] = std::round(p[j]);
  for (const core::SosSet& s : model.sosSets())
    for (int j : s.columns)
      if (std::abs(p[j]) <= sos_zero) p[j] = 0.0;
  return p;
}

IncumbentCheck checkIncumbent(const core::Model& model, std::span<const double> x,
                              const IncumbentTolerances& tol) {
  IncumbentCheck c;
  const int n = model.numColumns();
  if (static_cast<int>(x.size()) != n) {
    c.ok = false;
    c.message = "size: x has " + std::to_string(x.size()) + " entries, model " + std::to_string(n);
    return c;
  }
  auto violation = [](double v, double lo, double up) {
    if (v < lo) return (lo - v) / (1.0 + std::abs(lo));
    if (v > up) return (v - up) / (1.0 + std::abs(up));
    return 0.0;
  };
  for (int j = 0; j < n; ++j) {
    if (!std::isfinite(x[j])) {
      c.ok = false;
      c.message = "not finite: column " + std::to_string(j);
      return c;
    }
    const double v = violation(x[j], model.colLower()[j], model.colUpper()[j]);
    if (v > c.max_bound_violation) {
      c.max_bound_violation = v;
      c.worst_column = j;
    }
    if (model.types()[j] == core::VarType::Integer) {
      const double f = std::abs(x[j] - std::round(x[j]));
      c.max_integrality_violation = std::max(c.max_integrality_violation, f);
    }
  }
  std::vector<double> activity(model.numRows(), 0.0);
  model.matrix().multiplyAdd(std::vector<double>(x.begin(), x.end()), activity);
  for (int i = 0; i < model.numRows(); ++i) {
    const double v = violation(activity[i], model.rowLower()[i], model.rowUpper()[i]);
    if (v > c.max_row_violation) {
      c.max_row_violation = v;
      c.worst_row = i;
    }
  }
  const auto& sets = model.sosSets();
  for (int s = 0; s < static_cast<int>(sets.size()); ++s) {
    const std::vector<int> cols = sosOrder(sets[s]);
    if (!sosSatisfied(sets[s].type, cols, x, tol.sos_zero)) {
      c.violated_sos = s;
      break;
    }
  }
  // Indicators: where the binary sits at its active value, the row must hold.
  const auto& ind = model.indicators();
  for (int k = 0; k < static_cast<int>(ind.size()); ++k) {
    const core::IndicatorConstraint& q = ind[k];
    if (std::abs(x[q.binary] - q.active_value) > tol.integrality) continue;
    double a = 0.0;
    for (std::size_t t = 0; t < q.columns.size(); ++t) a += q.values[t] * x[q.columns[t]];
    const double v = violation(a, q.lower, q.upper);
    c.max_indicator_violation = std::max(c.max_indicator_violation, v);
    if (v > tol.feasibility && c.violated_indicator < 0) c.violated_indicator = k;
  }
  if (c.max_bound_violation > tol.feasibility)
    c.message += "bound violation " + std::to_string(c.max_bound_violation) + " at column " +
                 std::to_string(c.worst_column) + "; ";
  if (c.max_row_violation > tol.feasibility)
    c.message += "row violation " + std::to_string(c.max_row_violation) + " at row " +
                 std::to_string(c.worst_row) + "; ";
  if (c.max_integrality_violation > tol.integrality)
    c.message += "integrality violation " + std::to_string(c.max_integrality_violation) + "; ";
  if (c.violated_sos >= 0) c.message += "SOS " + sets[c.violated_sos].name + " violated; ";
  if (c.violated_indicator >= 0)
    c.message += "indicator " + ind[c.violated_indicator].name + " violated by " +
                 std::to_string(c.max_indicator_violation) + "; ";
  c.ok = c.message.empty();
  return c;
}

}  // namespace discern::milp
