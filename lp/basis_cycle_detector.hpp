#pragma once
/// \file basis_cycle_detector.hpp
/// Detects a simplex run that returns to a basis it has already visited several times.
///
/// In exact arithmetic the dual simplex never repeats a basis while its objective strictly
/// increases, and degenerate cycling is what the cost perturbation prevents (Koberstein 2005,
/// Sec. 6.2.2). In floating point a second kind of cycle exists: on a near-singular basis the
/// recomputed primal values carry rounding errors above the feasibility tolerance, every pivot
/// "repairs" one of them and the next refactorization brings another back, so the run revisits a
/// few bases forever (seen with rows equal up to 1e-9 under the polish tolerance 1e-9, and with
/// bounds of 1e12, whose ulp is 1e-4). Nothing then improves, and the run must stop.
///
/// The basis is identified by a Zobrist hash (Zobrist 1970): the XOR of a fixed pseudo-random
/// 64-bit key per basic variable (and per nonbasic variable at its upper bound, for the primal,
/// where bound flips change the point without changing the basis). The hash changes in O(1) per
/// pivot or flip. A hash seen `repeats` times means a cycle (a collision of two different bases
/// has probability ~2^-64 per pair).
#include <cstdint>
#include <unordered_map>

#include "lp/simplex_state.hpp"

namespace discern::lp {

class BasisCycleDetector {
 public:
  explicit BasisCycleDetector(int repeats) : repeats_(repeats) {}

  /// Key of "variable v is basic" (kind 0) or "v is nonbasic at its upper bound" (kind 1):
  /// splitmix64 of (2 v + kind) (Steele, Lea & Flood 2014).
  static std::uint64_t key(int v, int kind) {
    std::uint64_t z = 2 * static_cast<std::uint64_t>(v) + static_cast<std::uint64_t>(kind) +
                      0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  /// The hash of the state's basis, from scratch (O(m), or O(n + m) with the upper bounds).
  static std::uint64_t hashOf(const SimplexState& s, bool with_upper) {
    std::uint64_t h = 0;
    for (int v : s.basic) h ^= key(v, 0);
    if (with_upper)
      for (int v = 0; v < s.numVariables(); ++v)
        if (s.position[v] < 0 && s.at[v] == NonbasicAt::Upper) h ^= key(v, 1);
    return h;
  }

  void reset(std::uint64_t hash) {
    hash_ = hash;
    seen_.clear();
  }
  /// Toggles one key (a variable enters or leaves the basis, or flips to or from its upper bound).
  void toggle(int v, int kind) { hash_ ^= key(v, kind); }
  std::uint64_t hash() const { return hash_; }
  /// Replaces the hash (after a refactorization changed the basis).
  void set(std::uint64_t hash) { hash_ = hash; }

  /// Records the current basis; true when it has now been seen `repeats` times.
  bool visitAndCheck() { return ++seen_[hash_] >= repeats_; }

 private:
  int repeats_;
  std::uint64_t hash_ = 0;
  std::unordered_map<std::uint64_t, int> seen_;
};

}  // namespace discern::lp
