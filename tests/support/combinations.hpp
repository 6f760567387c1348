#pragma once
/// \file combinations.hpp
/// Test-only: the k-subsets of {0, ..., n - 1} in lexicographic order, for the brute-force
/// references that enumerate every choice of k active constraints (vertex enumeration).
///
/// \code
///   std::vector<int> pick = {0, 1, 2};               // the first 3-subset
///   do use(pick); while (test::nextCombination(pick, n));
/// \endcode
#include <vector>

namespace discern::test {

/// Advances `pick` (k increasing indices below n) to the next k-subset; false after the last.
inline bool nextCombination(std::vector<int>& pick, int n) {
  const int k = static_cast<int>(pick.size());
  int t = k - 1;
  while (t >= 0 && pick[t] == n - k + t) --t;
  if (t < 0) return false;
  ++pick[t];
  for (int s = t + 1; s < k; ++s) pick[s] = pick[s - 1] + 1;
  return true;
}

}  // namespace discern::test
