#pragma once
/// \file conflict_pool.hpp
/// The conflict constraints of the search: globally valid rows  a x >= lower  learnt from the
/// nodes the search proved empty (conflict_analysis.hpp), kept in a pool of fixed capacity and
/// propagated at every node with the model's rows (domain_propagation.hpp). A conflict that
/// has not propagated anything for the longest time gives way to a new one when the pool is
/// full (the aging of conflict pools: Achterberg 2007, Sec. 11.5; Witzig, Berthold & Heinz
/// 2017, "Experiments with conflict analysis in mixed integer programming", CPAIOR).
///
/// \code
///   ConflictPool pool(model.numColumns(), 2000);
///   const int slot = pool.add({3, 7}, {1.0, 1.0}, 1.0);   // x_3 + x_7 >= 1
///   for (int s : pool.conflictsOfColumn(3)) if (pool.active(s)) { /* pool.cols(s) ... */ }
/// \endcode
#include <cstdint>
#include <span>
#include <vector>

namespace discern::milp {

class ConflictPool {
 public:
  ConflictPool(int num_columns, int capacity);

  /// Stores  sum_k values[k] x_{cols[k]} >= lower  and returns its slot (-1 if the pool has no
  /// capacity). A full pool first evicts the conflict unused for the longest time.
  int add(std::vector<int> cols, std::vector<double> values, double lower);

  int capacity() const { return static_cast<int>(slots_.size()); }
  int size() const { return size_; }
  bool active(int slot) const { return slots_[slot].active; }
  std::span<const int> cols(int slot) const { return slots_[slot].cols; }
  std::span<const double> values(int slot) const { return slots_[slot].values; }
  double lower(int slot) const { return slots_[slot].lower; }
  /// The slots whose conflict has column j (active ones only).
  std::span<const int> conflictsOfColumn(int j) const { return column_slots_[j]; }
  /// The conflict in this slot tightened a bound or emptied a node: it stays longer.
  void markUsed(int slot) { slots_[slot].last_used = ++clock_; }
  /// Conflicts added so far (evicted ones included).
  std::int64_t added() const { return added_; }

 private:
  struct Slot {
    bool active = false;
    std::vector<int> cols;
    std::vector<double> values;
    double lower = 0.0;
    std::int64_t last_used = 0;
  };
  void evict(int slot);

  std::vector<Slot> slots_;
  std::vector<std::vector<int>> column_slots_;
  std::vector<int> free_;  ///< unused slots
  int size_ = 0;
  std::int64_t clock_ = 0;
  std::int64_t added_ = 0;
};

}  // namespace discern::milp
