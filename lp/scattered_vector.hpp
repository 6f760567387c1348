#pragma once
/// \file scattered_vector.hpp
/// A simplex vector kept as dense values plus the list of its nonzero entries.
///
/// The vectors of a simplex iteration (B^{-1} a_q, B^{-T} e_r, B^{-1} rho_r) have few nonzeros
/// on large sparse LPs, often under 10% of m ("hyper-sparsity", Hall & McKinnon 2005). Every
/// pass over all m entries then costs more than the arithmetic. A scattered vector (HiGHS'
/// HVector, glop's ScatteredColumn) lists the entries that may be nonzero, so loops, clearing
/// and copying cost O(number listed) instead of O(m).
///
/// Invariant: every nonzero of `value` is listed in `index`, each index at most once. A listed
/// entry may hold 0 (after a cancellation); loops over `index` must allow for that.
/// Updates that list new entries as they become nonzero (add(), the eta file) store
/// kListedZero instead of an exact 0 from a cancellation, so "value == 0" keeps meaning "not
/// listed" for them (HiGHS does the same with kHighsZero = 1e-50).
#include <algorithm>
#include <vector>

namespace discern::lp {

/// Stands for an exact zero in a listed entry (far below every tolerance of the solver).
constexpr double kListedZero = 1e-50;

struct ScatteredVector {
  std::vector<double> value;  ///< dense values, zero outside `index`
  std::vector<int> index;     ///< the entries that may be nonzero, each once

  /// All zero, of the given size.
  void resize(int size) {
    value.assign(size, 0.0);
    index.clear();
    index.reserve(size);
  }
  int size() const { return static_cast<int>(value.size()); }
  int count() const { return static_cast<int>(index.size()); }

  /// Sets every entry to zero, touching only the listed ones.
  void clear() {
    for (int i : index) value[i] = 0.0;
    index.clear();
  }
  /// value := e_i.
  void setUnit(int i) {
    clear();
    value[i] = 1.0;
    index.push_back(i);
  }
  /// value[i] += v, listing i if it was zero. For vectors built by clear() and add() alone
  /// (an exact cancellation leaves kListedZero, so i is never listed twice).
  void add(int i, double v) {
    if (value[i] == 0.0) index.push_back(i);
    const double sum = value[i] + v;
    value[i] = sum != 0.0 ? sum : kListedZero;
  }
  /// *this := other (same size), in O(count of both).
  void copyFrom(const ScatteredVector& other) {
    clear();
    index = other.index;
    for (int i : index) value[i] = other.value[i];
  }
  /// Rebuilds the index from the values by one pass over all entries (after a dense
  /// computation wrote `value` directly).
  void rebuildIndex() {
    const int n = size();
    index.resize(n);
    int count = 0;
    for (int i = 0; i < n; ++i) {  // i is always written, kept only if nonzero (no branch)
      index[count] = i;
      count += value[i] != 0.0;
    }
    index.resize(count);
  }
  /// Drops the listed entries that hold 0.
  void dropZeros() {
    index.erase(std::remove_if(index.begin(), index.end(), [&](int i) { return value[i] == 0.0; }),
                index.end());
  }
};

}  // namespace discern::lp
