#include "lp/presolve_matrix.hpp"

namespace discern::lp {

PresolveMatrix::PresolveMatrix(const core::SparseMatrix& a)
    : row_first_(a.rows, -1), col_first_(a.cols, -1), row_len_(a.rows, 0), col_len_(a.cols, 0) {
  const std::size_t nnz = a.index.size();
  row_.reserve(nnz);
  col_.reserve(nnz);
  value_.reserve(nnz);
  row_prev_.reserve(nnz);
  row_next_.reserve(nnz);
  col_prev_.reserve(nnz);
  col_next_.reserve(nnz);
  // Columns from last to first and each column bottom-up: every line then lists its entries
  // in increasing order (add() puts an entry at the front of both of its lines).
  for (int j = a.cols - 1; j >= 0; --j)
    for (int k = a.start[j + 1] - 1; k >= a.start[j]; --k) add(a.index[k], j, a.value[k]);
}

int PresolveMatrix::find(int i, int j) const {
  if (row_len_[i] <= col_len_[j]) {
    for (int e = row_first_[i]; e >= 0; e = row_next_[e])
      if (col_[e] == j) return e;
  } else {
    for (int e = col_first_[j]; e >= 0; e = col_next_[e])
      if (row_[e] == i) return e;
  }
  return -1;
}

void PresolveMatrix::remove(int e) {
  const int i = row_[e], j = col_[e];
  if (row_prev_[e] >= 0) row_next_[row_prev_[e]] = row_next_[e];
  else row_first_[i] = row_next_[e];
  if (row_next_[e] >= 0) row_prev_[row_next_[e]] = row_prev_[e];
  if (col_prev_[e] >= 0) col_next_[col_prev_[e]] = col_next_[e];
  else col_first_[j] = col_next_[e];
  if (col_next_[e] >= 0) col_prev_[col_next_[e]] = col_prev_[e];
  --row_len_[i];
  --col_len_[j];
  row_[e] = col_[e] = -1;
  free_.push_back(e);
}

void PresolveMatrix::add(int i, int j, double v) {
  int e;
  if (!free_.empty()) {
    e = free_.back();
    free_.pop_back();
  } else {
    e = static_cast<int>(row_.size());
    row_.push_back(0);
    col_.push_back(0);
    value_.push_back(0.0);
    row_prev_.push_back(-1);
    row_next_.push_back(-1);
    col_prev_.push_back(-1);
    col_next_.push_back(-1);
  }
  row_[e] = i;
  col_[e] = j;
  value_[e] = v;
  row_prev_[e] = -1;
  row_next_[e] = row_first_[i];
  if (row_first_[i] >= 0) row_prev_[row_first_[i]] = e;
  row_first_[i] = e;
  col_prev_[e] = -1;
  col_next_[e] = col_first_[j];
  if (col_first_[j] >= 0) col_prev_[col_first_[j]] = e;
  col_first_[j] = e;
  ++row_len_[i];
  ++col_len_[j];
}

void PresolveMatrix::clearRow(int i) {
  while (row_first_[i] >= 0) remove(row_first_[i]);
}

void PresolveMatrix::clearColumn(int j) {
  while (col_first_[j] >= 0) remove(col_first_[j]);
}

std::vector<std::pair<int, double>> PresolveMatrix::rowEntries(int i) const {
  std::vector<std::pair<int, double>> out;
  out.reserve(row_len_[i]);
  for (int e = row_first_[i]; e >= 0; e = row_next_[e]) out.push_back({col_[e], value_[e]});
  return out;
}

std::vector<std::pair<int, double>> PresolveMatrix::columnEntries(int j) const {
  std::vector<std::pair<int, double>> out;
  out.reserve(col_len_[j]);
  for (int e = col_first_[j]; e >= 0; e = col_next_[e]) out.push_back({row_[e], value_[e]});
  return out;
}

core::SparseMatrix PresolveMatrix::extract(const std::vector<int>& rows,
                                           const std::vector<int>& columns) const {
  std::vector<int> new_row(numRows(), -1);
  for (std::size_t r = 0; r < rows.size(); ++r) new_row[rows[r]] = static_cast<int>(r);
  std::vector<core::Triplet> t;
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (int e = col_first_[columns[c]]; e >= 0; e = col_next_[e])
      if (new_row[row_[e]] >= 0) t.push_back({new_row[row_[e]], static_cast<int>(c), value_[e]});
  return core::SparseMatrix::fromTriplets(static_cast<int>(rows.size()),
                                          static_cast<int>(columns.size()), std::move(t));
}

}  // namespace discern::lp
