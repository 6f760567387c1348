#include "milp/conflict_pool.hpp"

#include <algorithm>

namespace discern::milp {

ConflictPool::ConflictPool(int num_columns, int capacity)
    : slots_(static_cast<std::size_t>(std::max(0, capacity))), column_slots_(num_columns) {
  for (int s = capacity - 1; s >= 0; --s) free_.push_back(s);
}

void ConflictPool::evict(int slot) {
  Slot& s = slots_[slot];
  for (const int j : s.cols) {
    std::vector<int>& list = column_slots_[j];
    const auto it = std::find(list.begin(), list.end(), slot);
    if (it != list.end()) {
      *it = list.back();
      list.pop_back();
    }
  }
  s = Slot{};
  free_.push_back(slot);
  --size_;
}

int ConflictPool::add(std::vector<int> cols, std::vector<double> values, double lower) {
  if (slots_.empty()) return -1;
  if (free_.empty()) {
    int oldest = 0;
    for (int s = 1; s < capacity(); ++s)
      if (slots_[s].last_used < slots_[oldest].last_used) oldest = s;
    evict(oldest);
  }
  const int slot = free_.back();
  free_.pop_back();
  Slot& s = slots_[slot];
  s.active = true;
  s.cols = std::move(cols);
  s.values = std::move(values);
  s.lower = lower;
  s.last_used = ++clock_;
  for (const int j : s.cols) column_slots_[j].push_back(slot);
  ++size_;
  ++added_;
  return slot;
}

}  // namespace discern::milp
