#pragma once
/// \file name_index.hpp
/// `NameIndex`: a list of distinct names plus a hash table that finds a name's position in it.
/// `Model` keeps its row and column names in one each.
///
/// \code
///   discern::core::NameIndex names;
///   names.add("x");         // 0
///   names.add("y");         // 1
///   names.add("x");         // -1: already there, nothing added
///   names.find("y");        // 1 (takes a std::string_view: no std::string is built to search)
///   names.names()[0];       // "x"
/// \endcode
///
/// Why not std::unordered_map<std::string, int>: it stores each name a second time, in a node
/// of its own, and a lookup follows two or three pointers to nodes scattered over the heap.
/// Reading a large MPS file looks a name up for every matrix entry, so those cache misses (plus
/// one allocation per node) would be the largest cost of the reader. Here the table is one
/// flat array of small (hash, index) slots, at most half full, searched by linear probing: a
/// lookup usually reads one slot and then the one name it compares against.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace discern::core {

class NameIndex {
 public:
  /// Appends `name` and returns its index; returns -1 and adds nothing if it is already there.
  int add(std::string_view name);
  /// The index of `name`, or -1.
  int find(std::string_view name) const;
  bool contains(std::string_view name) const { return find(name) >= 0; }

  /// The names, in the order they were added (index k holds the name add returned k for).
  const std::vector<std::string>& names() const { return names_; }
  int size() const { return static_cast<int>(names_.size()); }

 private:
  struct Slot {
    std::uint32_t hash = 0;  ///< low 32 bits of the name's hash: most mismatches end here
    int index = -1;          ///< position in names_; -1 marks an empty slot
  };
  static std::uint32_t hashOf(std::string_view name);
  /// The slot holding `name`, or else the empty slot where it belongs. slots_ must be nonempty.
  std::size_t locate(std::string_view name, std::uint32_t hash) const;
  /// Doubles the table (at least 16 slots) and re-places every name by its stored hash.
  void grow();

  std::vector<std::string> names_;
  std::vector<Slot> slots_;  ///< size 0 or a power of two; at most half of the slots used
};

}  // namespace discern::core
