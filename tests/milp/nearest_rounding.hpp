#pragma once
/// \file nearest_rounding.hpp
/// Test helper: the model with every integer column fixed at the nearest rounding of x
/// (clamped to its bounds) and every SOS-1 set settled on its member of largest |x_k|; the
/// rounding that round-and-resolve starts from and the feasibility pump tries to beat,
/// computed here on its own.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/model.hpp"
#include "milp/sos_branching.hpp"

namespace discern::test {

inline core::Model nearestRoundingModel(const core::Model& m, const std::vector<double>& x) {
  core::Model f = m;
  for (int j = 0; j < m.numColumns(); ++j) {
    if (m.types()[j] != core::VarType::Integer) continue;
    const double v = std::clamp(std::round(x[j]), m.colLower()[j], m.colUpper()[j]);
    f.setColumnBounds(j, v, v);
  }
  for (const milp::SosSetView& s : milp::buildSosViews(m)) {
    std::size_t keep = 0;
    for (std::size_t k = 1; k < s.members.size(); ++k)
      if (std::abs(x[s.members[k]]) > std::abs(x[s.members[keep]])) keep = k;
    for (std::size_t k = 0; k < s.members.size(); ++k)
      if (k != keep) f.setColumnBounds(s.members[k], 0.0, 0.0);
  }
  return f;
}

}  // namespace discern::test
