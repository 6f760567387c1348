#include "milp/coefficient_tightening.hpp"

#include <cmath>
#include <vector>

namespace discern::milp {

core::Model tightenCoefficients(const core::Model& model, int& changed) {
  changed = 0;
  core::Model out = model;
  const core::SparseMatrix rows = model.matrix().transposed();
  const auto& lo = model.colLower();
  const auto& up = model.colUpper();
  auto binary = [&](int j) {
    return model.types()[j] == core::VarType::Integer && lo[j] == 0.0 && up[j] == 1.0;
  };
  std::vector<double> a;
  for (int i = 0; i < rows.cols; ++i) {
    const double rl = model.rowLower()[i], ru = model.rowUpper()[i];
    if (std::isfinite(rl) == std::isfinite(ru)) continue;  // ranged, equality or free
    const double sign = std::isfinite(ru) ? 1.0 : -1.0;
    double b = sign > 0 ? ru : -rl;
    const int begin = rows.start[i], end = rows.start[i + 1];
    a.assign(rows.value.begin() + begin, rows.value.begin() + end);
    double maxact = 0.0;
    bool finite = true;
    for (int k = begin; k < end && finite; ++k) {
      const int j = rows.index[k];
      const double v = sign * a[k - begin];
      const double m = std::max(v * lo[j], v * up[j]);
      if (!std::isfinite(m)) finite = false;
      maxact += m;
    }
    if (!finite) continue;
    const double tol = 1e-9 * (1.0 + std::abs(b));
    bool row_changed = false;
    for (int k = begin; k < end; ++k) {
      const int j = rows.index[k];
      if (!binary(j)) continue;
      const double v = sign * a[k - begin];
      if (v > 0) {
        const double d = b - (maxact - v);
        if (d > tol && d < v) {
          a[k - begin] = sign * (v - d);
          b -= d;
          maxact -= d;
          row_changed = true;
          ++changed;
        }
      } else if (v < 0) {
        const double d = b - (maxact + v);
        if (d > tol && d < -v) {
          a[k - begin] = sign * (v + d);
          row_changed = true;
          ++changed;
        }
      }
    }
    if (!row_changed) continue;
    for (int k = begin; k < end; ++k) {
      const double delta = a[k - begin] - rows.value[k];
      if (delta != 0.0) out.addCoefficient(i, rows.index[k], delta);
    }
    if (sign > 0) out.setRowBounds(i, rl, b);
    else out.setRowBounds(i, -b, ru);
  }
  return out;
}

}  // namespace discern::milp
