#include "core/name_index.hpp"

#include <algorithm>
#include <functional>

namespace discern::core {

std::uint32_t NameIndex::hashOf(std::string_view name) {
  return static_cast<std::uint32_t>(std::hash<std::string_view>{}(name));
}

// Linear probing: start at the slot the hash picks and step right (wrapping around) until the
// name or an empty slot turns up. The table is never more than half full, so the search ends
// soon; the string comparison runs only when the stored hash matches.
std::size_t NameIndex::locate(std::string_view name, std::uint32_t hash) const {
  const std::size_t mask = slots_.size() - 1;  // size is a power of two
  for (std::size_t s = hash & mask;; s = (s + 1) & mask) {
    const Slot& slot = slots_[s];
    if (slot.index < 0 || (slot.hash == hash && names_[slot.index] == name)) return s;
  }
}

int NameIndex::find(std::string_view name) const {
  if (slots_.empty()) return -1;
  return slots_[locate(name, hashOf(name))].index;
}

int NameIndex::add(std::string_view name) {
  if (2 * (names_.size() + 1) > slots_.size()) grow();
  const std::uint32_t hash = hashOf(name);
  Slot& slot = slots_[locate(name, hash)];
  if (slot.index >= 0) return -1;  // already there
  slot = {hash, size()};
  names_.emplace_back(name);
  return slot.index;
}

// The stored 32-bit hashes give the new positions, so no name is hashed again.
void NameIndex::grow() {
  const std::vector<Slot> old = std::move(slots_);
  slots_.assign(std::max<std::size_t>(16, 2 * old.size()), Slot{});
  const std::size_t mask = slots_.size() - 1;
  for (const Slot& slot : old) {
    if (slot.index < 0) continue;
    std::size_t s = slot.hash & mask;
    while (slots_[s].index >= 0) s = (s + 1) & mask;
    slots_[s] = slot;
  }
}

}  // namespace discern::core
