#include "milp/pseudocosts.hpp"

#include <algorithm>

namespace discern::milp {

namespace {
constexpr double kConflictGrowth = 1.02;   ///< each conflict weighs this much more than the last
constexpr double kConflictRescale = 1e100; ///< weights are scaled down before they reach this
/// The histories change a score by at most this relative amount: they decide only between
/// columns of the same predicted gain.
constexpr double kHistoryTieBreak = 1e-6;
double mapScore(double s) { return s / (1.0 + s); }
}  // namespace

Pseudocosts::Pseudocosts(int columns, double conflict_weight, double inference_weight)
    : sum_down_(columns, 0.0), sum_up_(columns, 0.0), n_down_(columns, 0), n_up_(columns, 0),
      conflict_weight_(conflict_weight), inference_weight_(inference_weight),
      conflict_down_(columns, 0.0), conflict_up_(columns, 0.0), inference_down_(columns, 0.0),
      inference_up_(columns, 0.0), n_inference_down_(columns, 0), n_inference_up_(columns, 0) {}

void Pseudocosts::addConflict(int col, bool up) {
  (up ? conflict_up_ : conflict_down_)[col] += conflict_increment_;
  conflict_total_ += conflict_increment_;
  conflict_increment_ *= kConflictGrowth;
  if (conflict_increment_ > kConflictRescale) {
    const double scale = 1.0 / conflict_increment_;
    for (double& v : conflict_down_) v *= scale;
    for (double& v : conflict_up_) v *= scale;
    conflict_total_ *= scale;
    conflict_increment_ = 1.0;
  }
}

void Pseudocosts::addInferences(int col, bool up, int count) {
  (up ? inference_up_ : inference_down_)[col] += count;
  ++(up ? n_inference_up_ : n_inference_down_)[col];
  inference_total_ += count;
  ++inference_count_;
}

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
  return score(col, f * value(col, false), (1.0 - f) * value(col, true));
}

double Pseudocosts::score(int col, double down_gain, double up_gain) const {
  constexpr double eps = 1e-6;
  double history = 0.0;
  if (conflict_total_ > 0.0) {
    const double avg = conflict_total_ / (2.0 * static_cast<double>(conflict_down_.size()));
    history += conflict_weight_ *
               mapScore(productScore(conflict_down_[col], conflict_up_[col]) / std::max(eps, avg * avg));
  }
  if (inference_count_ > 0) {
    const double avg = inference_total_ / static_cast<double>(inference_count_);
    auto mean = [&](double sum, int n) { return n > 0 ? sum / n : avg; };
    history += inference_weight_ *
               mapScore(productScore(mean(inference_down_[col], n_inference_down_[col]),
                                     mean(inference_up_[col], n_inference_up_[col])) /
                        std::max(eps, avg * avg));
  }
  return productScore(down_gain, up_gain) * (1.0 + kHistoryTieBreak * history);
}

}  // namespace discern::milp
