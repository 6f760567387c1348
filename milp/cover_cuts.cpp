#include "milp/cover_cuts.hpp"

#include <algorithm>
#include <cmath>

namespace discern::milp {

CoverSeparator::CoverSeparator(const core::Model& model)
    : rows_(model.matrix().transposed()),
      row_lower_(model.rowLower()),
      row_upper_(model.rowUpper()),
      is_int_(model.numColumns(), 0) {
  for (int j = 0; j < model.numColumns(); ++j)
    is_int_[j] = model.types()[j] == core::VarType::Integer;
}

void CoverSeparator::separate(const std::vector<double>& x, const std::vector<double>& lo,
                              const std::vector<double>& up, double min_violation, int max_cuts,
                              std::vector<Cut>& out) const {
  struct Item {
    int col;
    double a;      // > 0 after complementing
    double xs;     // x* of the (possibly complemented) binary
    bool complemented;
  };
  std::vector<Item> items;
  const int added_before = static_cast<int>(out.size());
  for (int i = 0; i < rows_.cols && static_cast<int>(out.size()) - added_before < max_cuts; ++i) {
    for (int side = 0; side < 2; ++side) {
      const double rhs = side == 0 ? row_upper_[i] : -row_lower_[i];
      if (!std::isfinite(rhs)) continue;
      const double sign = side == 0 ? 1.0 : -1.0;  // side 1: -a x <= -rl
      double b = rhs;
      items.clear();
      bool ok = true;
      for (int k = rows_.start[i]; k < rows_.start[i + 1] && ok; ++k) {
        const int j = rows_.index[k];
        const double a = sign * rows_.value[k];
        const bool binary = is_int_[j] && lo[j] == 0.0 && up[j] == 1.0;
        if (!binary) {
          const double m = a > 0 ? a * lo[j] : a * up[j];  // smallest term
          if (!std::isfinite(m)) ok = false;
          else b -= m;
          continue;
        }
        if (a > 0) items.push_back({j, a, x[j], false});
        else {
          b -= a;
          items.push_back({j, -a, 1.0 - x[j], true});
        }
      }
      if (!ok || items.size() < 2 || b < 0) continue;
      double total = 0.0;
      for (const Item& it : items) total += it.a;
      if (total <= b + 1e-9) continue;  // no cover exists
      std::sort(items.begin(), items.end(), [](const Item& p, const Item& q) {
        return (1.0 - p.xs) / p.a < (1.0 - q.xs) / q.a;
      });
      double weight = 0.0, slack_sum = 0.0, amax = 0.0;
      std::size_t size = 0;
      while (size < items.size() && weight <= b + 1e-9) {
        weight += items[size].a;
        slack_sum += 1.0 - items[size].xs;
        amax = std::max(amax, items[size].a);
        ++size;
      }
      if (weight <= b + 1e-9) continue;
      Cut cut;
      double lhs = 0.0;
      double upper = static_cast<double>(size) - 1.0;
      for (std::size_t k = 0; k < items.size(); ++k) {
        if (k >= size && items[k].a < amax) continue;  // extension: a_j >= max over the cover
        lhs += items[k].xs;
        cut.cols.push_back(items[k].col);
        if (items[k].complemented) {
          cut.values.push_back(-1.0);
          upper -= 1.0;
        } else {
          cut.values.push_back(1.0);
        }
      }
      if (lhs - (static_cast<double>(size) - 1.0) <= min_violation) continue;
      (void)slack_sum;
      cut.upper = upper;
      out.push_back(std::move(cut));
    }
  }
}

}  // namespace discern::milp
