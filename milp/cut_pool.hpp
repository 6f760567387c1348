#pragma once
/// \file cut_pool.hpp
/// The root cut pool: every cut a separator produces is stored once (duplicates, same support
/// and coefficients up to a positive factor, are dropped). A round takes from the pool the cuts
/// violated by the current LP point, most efficacious first, skipping a cut nearly parallel to
/// one already taken in the round (cosine of the angle above `max_parallelism`; Achterberg
/// 2007, Sec. 8.9); cuts not taken stay in the pool for later rounds.
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "milp/cut.hpp"

namespace discern::milp {

class CutPool {
 public:
  /// Stores the cut (normalised to max |coefficient| = 1); false if it was there already.
  bool add(Cut cut);
  /// Up to max_cuts pool cuts with efficacy > min_efficacy at x, removed from the pool.
  std::vector<Cut> select(const std::vector<double>& x, int max_cuts, double min_efficacy,
                          double max_parallelism);
  std::size_t size() const { return cuts_.size(); }

 private:
  static std::uint64_t fingerprint(const Cut& c);
  std::vector<Cut> cuts_;
  std::unordered_set<std::uint64_t> seen_;
};

}  // namespace discern::milp
