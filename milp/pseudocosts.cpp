#include "milp/pseudocosts.hpp"

#include <algorithm>

namespace discern::milp {

Pseudocosts::Pseudocosts(int columns)
    : sum_down_(columns, 0.0), sum_up_(columns, 0.0), n_down_(columns, 0), n_up_(columns, 0) {}

void Pseudocosts::update(int col, bool up, double unit_gain) {
  unit_gain = std::max(0.0, unit_gain);
  if (up) {
    sum_up_[col] += unit_gain;
    ++n_up_[col];
    total_up_ += unit_gain;
    ++count_up_;
  } else {
    sum_down_[col] += unit_gain;
    ++n_down_[col];
    total_down_ += unit_gain;
    ++count_down_;
  }
}

double Pseudocosts::value(int col, bool up) const {
  if (up) {
    if (n_up_[col] > 0) return sum_up_[col] / n_up_[col];
    return count_up_ > 0 ? total_up_ / count_up_ : 1.0;
  }
  if (n_down_[col] > 0) return sum_down_[col] / n_down_[col];
  return count_down_ > 0 ? total_down_ / count_down_ : 1.0;
}

double Pseudocosts::productScore(double down_gain, double up_gain) {
  constexpr double eps = 1e-6;
  return std::max(down_gain, eps) * std::max(up_gain, eps);
}

double Pseudocosts::score(int col, double f) const {
  return productScore(f * value(col, false), (1.0 - f) * value(col, true));
}

}  // namespace discern::milp
