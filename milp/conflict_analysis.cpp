#include "milp/conflict_analysis.hpp"

#include <algorithm>
#include <cmath>

namespace discern::milp {

ConflictAnalysis::ConflictAnalysis(int num_columns, const Options& options)
    : options_(options), z_(num_columns, 0.0), in_support_(num_columns, 0) {
  support_.reserve(num_columns);
}

std::optional<Conflict> ConflictAnalysis::dualProof(const CutRows& rows,
                                                    const std::vector<double>& farkas,
                                                    const std::vector<double>& lo,
                                                    const std::vector<double>& up,
                                                    const std::vector<double>& global_lo,
                                                    const std::vector<double>& global_up) {
  const Options& options = options_;
  std::vector<double>& z = z_;
  // z_ and in_support_ are zero outside support_, and are left so.
  for (const int j : support_) z[j] = 0.0, in_support_[j] = 0;
  support_.clear();
  const int m = std::min<int>(rows.size(), static_cast<int>(farkas.size()));
  double ymax = 0.0;
  for (int i = 0; i < m; ++i) ymax = std::max(ymax, std::abs(farkas[i]));
  if (ymax == 0.0) return std::nullopt;
  // beta and z = A^T y over the rows with a multiplier that counts.
  const int n = rows.numColumns();
  std::vector<int>& support = support_;
  double beta = 0.0, magnitude = 0.0;  // magnitude: sum |y_i| |b_i|, for the safety
  for (int i = 0; i < m; ++i) {
    const double y = farkas[i];
    if (std::abs(y) <= options.conflict_multiplier_zero * ymax) continue;
    const double b = y > 0 ? rows.lower(i) : rows.upper(i);
    if (!std::isfinite(b)) return std::nullopt;
    beta += y * b;
    magnitude += std::abs(y * b);
    const auto cols = rows.cols(i);
    const auto vals = rows.values(i);
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const int j = cols[k];
      if (!in_support_[j]) in_support_[j] = 1, support.push_back(j);
      z[j] += y * vals[k];
    }
  }
  double zmax = 0.0;
  for (const int j : support) zmax = std::max(zmax, std::abs(z[j]));
  if (zmax == 0.0) return std::nullopt;
  // Terms at their global bound move to the right-hand side; so do negligible ones.
  Conflict c;
  double local_max = 0.0;  // max of the kept terms over the node's box
  for (const int j : support) {
    const double zj = z[j];
    if (zj == 0.0) continue;
    const double global = zj > 0 ? global_up[j] : global_lo[j];
    const double local = zj > 0 ? up[j] : lo[j];
    const bool negligible = std::abs(zj) <= options.conflict_multiplier_zero * zmax;
    if (std::isfinite(global) && (local == global || negligible)) {
      beta -= zj * global;
      magnitude += std::abs(zj * global);
      continue;
    }
    if (negligible) continue;  // an infinite global bound: the term cannot be bounded away
    if (!std::isfinite(local)) return std::nullopt;
    c.cols.push_back(j);
    c.values.push_back(zj);
    local_max += zj * local;
    magnitude += std::abs(zj * local);
  }
  beta -= options.conflict_safety * (1.0 + magnitude);
  const double max_columns =
      options.conflict_max_density * static_cast<double>(n) + options.conflict_extra_columns;
  if (c.cols.empty() || static_cast<double>(c.cols.size()) > max_columns) return std::nullopt;
  if (local_max >= beta - options.conflict_min_violation * (1.0 + std::abs(beta)))
    return std::nullopt;
  // The kept terms, scaled to a largest coefficient of 1.
  double cmax = 0.0;
  for (const double v : c.values) cmax = std::max(cmax, std::abs(v));
  for (double& v : c.values) v /= cmax;
  c.lower = beta / cmax;
  return c;
}

}  // namespace discern::milp
