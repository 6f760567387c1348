#include "milp/point_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <numeric>

namespace discern::milp {
namespace {

/// printf into a std::string (milp/ depends on the standard library alone).
template <typename... Args>
std::string format(const char* spec, Args... args) {
  const int n = std::snprintf(nullptr, 0, spec, args...);
  std::string s(static_cast<std::size_t>(std::max(n, 0)), '\0');
  std::snprintf(s.data(), s.size() + 1, spec, args...);
  return s;
}

/// max(lower - a, a - upper, 0) / (1 + |violated bound|).
double relativeViolation(double a, double lower, double upper) {
  double v = 0.0;
  if (a < lower) v = (lower - a) / (1.0 + std::abs(lower));
  if (a > upper) v = std::max(v, (a - upper) / (1.0 + std::abs(upper)));
  return v;
}

void checkColumns(const core::Model& model, std::span<const double> x,
                  const PointCheckTolerances& tol, PointCheckReport& r) {
  const auto& names = model.columnNames();
  for (int j = 0; j < model.numColumns(); ++j) {
    const double lo = model.colLower()[j], up = model.colUpper()[j];
    const double v = relativeViolation(x[j], lo, up);
    r.max_bound_violation = std::max(r.max_bound_violation, v);
    if (v > tol.feasibility)
      r.failures.push_back(format("column %s = %.12g outside [%.12g, %.12g]", names[j].c_str(), x[j],
                                   lo, up));
    if (model.types()[j] != core::VarType::Integer) continue;
    const double f = std::abs(x[j] - std::round(x[j]));
    r.max_integrality_violation = std::max(r.max_integrality_violation, f);
    if (f > tol.integrality)
      r.failures.push_back(format("integer column %s = %.12g is fractional", names[j].c_str(), x[j]));
  }
}

void checkRows(const core::Model& model, std::span<const double> x,
               const PointCheckTolerances& tol, PointCheckReport& r) {
  // a = A x, column by column over the CSC matrix.
  const core::SparseMatrix& a = model.matrix();
  std::vector<double> activity(static_cast<std::size_t>(model.numRows()), 0.0);
  for (int j = 0; j < model.numColumns(); ++j)
    for (int k = a.start[j]; k < a.start[j + 1]; ++k) activity[a.index[k]] += a.value[k] * x[j];
  for (int i = 0; i < model.numRows(); ++i) {
    const double lo = model.rowLower()[i], up = model.rowUpper()[i];
    const double v = relativeViolation(activity[i], lo, up);
    r.max_row_violation = std::max(r.max_row_violation, v);
    if (v > tol.feasibility)
      r.failures.push_back(format("row %s: activity %.12g outside [%.12g, %.12g]",
                                   model.rowNames()[i].c_str(), activity[i], lo, up));
  }
}

/// SOS-1: at most one nonzero member; SOS-2: at most two, adjacent in the order of the weights.
void checkSos(const core::Model& model, std::span<const double> x,
              const PointCheckTolerances& tol, PointCheckReport& r) {
  for (const core::SosSet& set : model.sosSets()) {
    std::vector<std::size_t> order(set.columns.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t p, std::size_t q) { return set.weights[p] < set.weights[q]; });
    std::vector<std::size_t> nonzero;  // positions in weight order
    for (std::size_t p = 0; p < order.size(); ++p)
      if (std::abs(x[set.columns[order[p]]]) > tol.sos_zero) nonzero.push_back(p);
    const bool one = set.type == core::SosType::One;
    const bool adjacent_pair = nonzero.size() == 2 && nonzero[1] == nonzero[0] + 1;
    if (nonzero.size() <= 1 || (!one && adjacent_pair)) continue;
    r.failures.push_back(format("SOS-%d set %s: %zu nonzero members%s", one ? 1 : 2, set.name.c_str(),
                                 nonzero.size(),
                                     !one && nonzero.size() == 2 ? " (not adjacent)" : ""));
  }
}

/// z = v => lower <= a^T x <= upper. The row is imposed when z rounds to v; a fractional z is
/// reported by the integrality check (an indicator's binary is an integer column).
void checkIndicators(const core::Model& model, std::span<const double> x,
                     const PointCheckTolerances& tol, PointCheckReport& r) {
  const auto& names = model.columnNames();
  for (const core::IndicatorConstraint& ind : model.indicators()) {
    if (std::round(x[ind.binary]) != static_cast<double>(ind.active_value)) continue;
    ++r.active_indicators;
    double a = 0.0;
    for (std::size_t t = 0; t < ind.columns.size(); ++t) a += ind.values[t] * x[ind.columns[t]];
    const double v = relativeViolation(a, ind.lower, ind.upper);
    r.max_indicator_violation = std::max(r.max_indicator_violation, v);
    if (v > tol.feasibility)
      r.failures.push_back(format(
          "indicator %s: %s = %.12g is active but the activity %.12g is outside [%.12g, %.12g]",
          ind.name.c_str(), names[ind.binary].c_str(), x[ind.binary], a, ind.lower, ind.upper));
  }
}

void checkObjective(const core::Model& model, std::span<const double> x, double reported_objective,
                    double reported_bound, const PointCheckTolerances& tol, PointCheckReport& r) {
  double obj = model.objectiveConstant();
  for (int j = 0; j < model.numColumns(); ++j) obj += model.cost()[j] * x[j];
  r.objective = obj;
  const double scale = std::max(1.0, std::abs(obj));
  if (!std::isnan(reported_objective) &&
      !(std::abs(obj - reported_objective) <= tol.objective * scale))
    r.failures.push_back(format("reported objective %.12g, but c^T x + c0 = %.12g",
                                 reported_objective, obj));
  if (std::isnan(reported_bound)) return;
  // How much better than the point the bound claims to be; a valid dual bound claims nothing.
  const double better = model.sense() == core::ObjectiveSense::Minimize ? reported_bound - obj
                                                                        : obj - reported_bound;
  if (better > tol.objective * scale)
    r.failures.push_back(format(
        "bound %.12g is on the wrong side of the objective %.12g (not a valid dual bound)",
        reported_bound, obj));
}

}  // namespace

std::string PointCheckReport::summary() const {
  if (ok)
    return format(
        "point checked on the original model: max bound violation %.2e, row %.2e, "
        "integrality %.2e, %d SOS sets hold, %d indicators hold (%d active, max violation "
        "%.2e), objective %.12g",
        max_bound_violation, max_row_violation, max_integrality_violation, sos_sets, indicators,
        active_indicators, max_indicator_violation, objective);
  if (failures.empty()) return "point check failed";
  std::string s = failures.front();
  if (failures.size() > 1) s += format(" (and %zu more)", failures.size() - 1);
  return s;
}

PointCheckReport checkPoint(const core::Model& model, std::span<const double> x,
                            double reported_objective, double reported_bound,
                            const PointCheckTolerances& tol) {
  PointCheckReport r;
  r.sos_sets = static_cast<int>(model.sosSets().size());
  r.indicators = static_cast<int>(model.indicators().size());
  const int n = model.numColumns();
  if (x.size() != static_cast<std::size_t>(n)) {
    r.failures.push_back(format("the point has %zu values for %d columns", x.size(), n));
    r.ok = false;
    return r;
  }
  for (int j = 0; j < n; ++j)
    if (!std::isfinite(x[j]))
      r.failures.push_back(format("column %s is not finite", model.columnNames()[j].c_str()));
  if (!r.failures.empty()) {
    r.ok = false;
    return r;
  }
  checkColumns(model, x, tol, r);
  checkRows(model, x, tol, r);
  checkSos(model, x, tol, r);
  checkIndicators(model, x, tol, r);
  checkObjective(model, x, reported_objective, reported_bound, tol, r);
  r.ok = r.failures.empty();
  return r;
}

}  // namespace discern::milp
