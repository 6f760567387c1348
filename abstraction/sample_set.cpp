#include "abstraction/sample_set.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace discern::abstraction {

void SampleSet::add(std::span<const double> q, double p, double eps_q, double eps_p) {
  if (static_cast<int>(q.size()) != dim_)
    throw core::InputError("sample has " + std::to_string(q.size()) + " inputs, expected " +
                           std::to_string(dim_));
  for (double v : q)
    if (!std::isfinite(v)) throw core::InputError({}, 0, "q", "non-finite input value");
  if (!std::isfinite(p)) throw core::InputError({}, 0, "p", "non-finite output value");
  if (!std::isfinite(eps_q) || eps_q < 0.0)
    throw core::InputError({}, 0, "eps_q", "noise bound must be finite and >= 0");
  if (!std::isfinite(eps_p) || eps_p < 0.0)
    throw core::InputError({}, 0, "eps_p", "noise bound must be finite and >= 0");
  q_.insert(q_.end(), q.begin(), q.end());
  p_.push_back(p);
  eps_q_.push_back(eps_q);
  eps_p_.push_back(eps_p);
}

void SampleSet::reserve(std::size_t count) {
  q_.reserve(count * static_cast<std::size_t>(dim_));
  p_.reserve(count);
  eps_q_.reserve(count);
  eps_p_.reserve(count);
}

double SampleSet::minOutput() const {
  return p_.empty() ? 0.0 : *std::min_element(p_.begin(), p_.end());
}
double SampleSet::maxOutput() const {
  return p_.empty() ? 0.0 : *std::max_element(p_.begin(), p_.end());
}

void SampleSet::inputRange(std::vector<double>& lo, std::vector<double>& hi) const {
  lo.assign(dim_, 0.0);
  hi.assign(dim_, 0.0);
  if (empty()) return;
  for (int k = 0; k < dim_; ++k) lo[k] = hi[k] = q(0)[k];
  for (std::size_t j = 1; j < size(); ++j)
    for (int k = 0; k < dim_; ++k) {
      lo[k] = std::min(lo[k], q(j)[k]);
      hi[k] = std::max(hi[k], q(j)[k]);
    }
}

}  // namespace discern::abstraction
