#include "core/sparse_matrix.hpp"

#include <algorithm>

namespace discern::core {

SparseMatrix SparseMatrix::fromTriplets(int rows, int cols, std::vector<Triplet> entries) {
  std::sort(entries.begin(), entries.end(), [](const Triplet& a, const Triplet& b) {
    return a.col != b.col ? a.col < b.col : a.row < b.row;
  });
  SparseMatrix m;
  m.rows = rows;
  m.cols = cols;
  m.start.assign(cols + 1, 0);
  m.index.reserve(entries.size());
  m.value.reserve(entries.size());
  std::size_t k = 0;
  for (int j = 0; j < cols; ++j) {
    while (k < entries.size() && entries[k].col == j) {
      const int r = entries[k].row;
      double v = 0.0;
      while (k < entries.size() && entries[k].col == j && entries[k].row == r) v += entries[k++].value;
      if (v != 0.0) {
        m.index.push_back(r);
        m.value.push_back(v);
      }
    }
    m.start[j + 1] = static_cast<int>(m.index.size());
  }
  return m;
}

SparseMatrix SparseMatrix::transposed() const {
  SparseMatrix t;
  t.rows = cols;
  t.cols = rows;
  t.start.assign(rows + 1, 0);
  for (int r : index) ++t.start[r + 1];
  for (int i = 0; i < rows; ++i) t.start[i + 1] += t.start[i];
  t.index.resize(index.size());
  t.value.resize(value.size());
  std::vector<int> next(t.start.begin(), t.start.end() - 1);
  for (int j = 0; j < cols; ++j) {
    for (int k = start[j]; k < start[j + 1]; ++k) {
      const int pos = next[index[k]]++;
      t.index[pos] = j;
      t.value[pos] = value[k];
    }
  }
  return t;
}

void SparseMatrix::multiplyAdd(const std::vector<double>& x, std::vector<double>& y,
                               double alpha) const {
  for (int j = 0; j < cols; ++j) {
    const double xj = alpha * x[j];
    if (xj == 0.0) continue;
    for (int k = start[j]; k < start[j + 1]; ++k) y[index[k]] += value[k] * xj;
  }
}

void SparseMatrix::transposeMultiplyAdd(const std::vector<double>& x, std::vector<double>& y,
                                        double alpha) const {
  for (int j = 0; j < cols; ++j) y[j] += alpha * columnDot(j, x);
}

double SparseMatrix::columnDot(int j, const std::vector<double>& x) const {
  double s = 0.0;
  for (int k = start[j]; k < start[j + 1]; ++k) s += value[k] * x[index[k]];
  return s;
}

}  // namespace discern::core
