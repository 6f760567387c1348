#pragma once
/// \file shifted_geomean.hpp
/// The shifted geometric mean of the benchmark tables (Achterberg 2007, "Constraint Integer
/// Programming", PhD thesis, TU Berlin, appendix A):
///
///     sgm_s(t_1, ..., t_n) = exp( (1/n) sum_i log(t_i + s) ) - s,
///
/// a mean of running times that neither the easy instances (the shift s bounds their weight)
/// nor a few hard ones (the logarithm) dominate. Times below 0 count as 0; no values give 0.
///
/// \code
///   bench::ShiftedGeometricMean mean(1.0);        // shift 1 s
///   for (const Run& r : runs) mean.add(r.seconds);
///   fmt::print("sgm {:.2f} s\n", mean.value());
///   // or at once: bench::shiftedGeometricMean(seconds, 1.0)
/// \endcode
#include <algorithm>
#include <cmath>
#include <span>

namespace discern::bench {

class ShiftedGeometricMean {
 public:
  explicit ShiftedGeometricMean(double shift) : shift_(shift) {}

  void add(double value) {
    log_sum_ += std::log(std::max(0.0, value) + shift_);
    ++count_;
  }
  int count() const { return count_; }
  double shift() const { return shift_; }
  double value() const {
    return count_ > 0 ? std::exp(log_sum_ / static_cast<double>(count_)) - shift_ : 0.0;
  }

 private:
  double shift_;
  double log_sum_ = 0.0;
  int count_ = 0;
};

inline double shiftedGeometricMean(std::span<const double> values, double shift) {
  ShiftedGeometricMean mean(shift);
  for (const double v : values) mean.add(v);
  return mean.value();
}

}  // namespace discern::bench
