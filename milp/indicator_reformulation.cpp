#include "milp/indicator_reformulation.hpp"

#include <cmath>
#include <string>
#include <unordered_map>

namespace discern::milp {

namespace {

/// A copy of the model's columns, rows, objective and SOS sets (no indicators).
core::Model copyWithoutIndicators(const core::Model& m) {
  core::Model out;
  out.setName(m.name());
  out.setSense(m.sense());
  out.setObjectiveName(m.objectiveName());
  out.setObjectiveConstant(m.objectiveConstant());
  for (int j = 0; j < m.numColumns(); ++j)
    out.addColumn(m.columnNames()[j], m.colLower()[j], m.colUpper()[j], m.cost()[j],
                  m.types()[j]);
  const core::SparseMatrix rows = m.matrix().transposed();
  for (int i = 0; i < m.numRows(); ++i) {
    const std::size_t b = rows.start[i], e = rows.start[i + 1];
    out.addRow(m.rowNames()[i], m.rowLower()[i], m.rowUpper()[i],
               std::span<const int>(rows.index.data() + b, e - b),
               std::span<const double>(rows.value.data() + b, e - b));
  }
  for (const core::SosSet& s : m.sosSets())
    out.addSos(s.type, s.name, s.columns, s.weights, s.priority);
  return out;
}

}  // namespace

IndicatorReformulation reformulateIndicators(const core::Model& m, bool use_big_m,
                                             double max_big_m) {
  IndicatorReformulation r;
  r.model = copyWithoutIndicators(m);
  r.original_columns = m.numColumns();
  core::Model& out = r.model;
  std::unordered_map<int, int> complement;  // z -> w = 1 - z
  auto fresh = [&](const std::string& base) {
    std::string name = base;
    for (int k = 1; out.findColumn(name) || out.findRow(name); ++k) name = base + "~" + std::to_string(k);
    return name;
  };
  for (const core::IndicatorConstraint& q : m.indicators()) {
    std::vector<int> cols = q.columns;
    std::vector<double> vals = q.values;
    // activity bounds of a x over the column bounds
    double minact = 0.0, maxact = 0.0;
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double a = vals[k], l = m.colLower()[cols[k]], u = m.colUpper()[cols[k]];
      minact += a > 0 ? a * l : a * u;
      maxact += a > 0 ? a * u : a * l;
    }
    const double mu = std::isfinite(q.upper) ? maxact - q.upper : 0.0;
    const double ml = std::isfinite(q.lower) ? q.lower - minact : 0.0;
    const bool finite_m = std::isfinite(mu) && std::isfinite(ml) && !std::isnan(mu) &&
                          !std::isnan(ml) && std::max(mu, ml) <= max_big_m;
    if (use_big_m && finite_m) {
      // v = 1: d = 1 - z;  v = 0: d = z.  a x - M_u d <= up,  a x + M_l d >= lo
      const double sign = q.active_value == 1 ? -1.0 : 1.0;  // d = sign * z + (v == 1)
      const double d0 = q.active_value == 1 ? 1.0 : 0.0;
      if (std::isfinite(q.upper) && mu > 0) {
        std::vector<int> c = cols;
        std::vector<double> v = vals;
        c.push_back(q.binary);
        v.push_back(-std::max(0.0, mu) * sign);
        out.addRow(fresh(q.name + "~up"), -core::kInf, q.upper + std::max(0.0, mu) * d0, c, v);
      } else if (std::isfinite(q.upper)) {
        out.addRow(fresh(q.name + "~up"), -core::kInf, q.upper, cols, vals);
      }
      if (std::isfinite(q.lower) && ml > 0) {
        std::vector<int> c = cols;
        std::vector<double> v = vals;
        c.push_back(q.binary);
        v.push_back(std::max(0.0, ml) * sign);
        out.addRow(fresh(q.name + "~lo"), q.lower - std::max(0.0, ml) * d0, core::kInf, c, v);
      } else if (std::isfinite(q.lower)) {
        out.addRow(fresh(q.name + "~lo"), q.lower, core::kInf, cols, vals);
      }
      ++r.big_m;
      continue;
    }
    int literal = q.binary;
    if (q.active_value == 0) {
      auto it = complement.find(q.binary);
      if (it == complement.end()) {
        const int w = out.addColumn(fresh(m.columnNames()[q.binary] + "~not"), 0.0, 1.0, 0.0,
                                    core::VarType::Integer);
        out.addRow(fresh(m.columnNames()[q.binary] + "~not"), 1.0, 1.0, {q.binary, w}, {1.0, 1.0});
        it = complement.emplace(q.binary, w).first;
      }
      literal = it->second;
    }
    const double s_lower = !std::isfinite(q.lower) ? 0.0 : -core::kInf;
    const double s_upper = !std::isfinite(q.upper) ? 0.0 : core::kInf;
    const int s = out.addColumn(fresh(q.name + "~slack"), s_lower, s_upper, 0.0);
    cols.push_back(s);
    vals.push_back(-1.0);
    out.addRow(fresh(q.name), q.lower, q.upper, cols, vals);
    out.addSos(core::SosType::One, fresh(q.name + "~sos"), {s, literal}, {1.0, 2.0});
    ++r.native;
  }
  return r;
}

}  // namespace discern::milp
