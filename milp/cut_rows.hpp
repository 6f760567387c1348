#pragma once
/// \file cut_rows.hpp
/// The rows of the root LP as the cut separators read them: the model's rows followed by the
/// cuts added so far (row i of the LP is row i here), stored row-wise, with the bounds
/// rl_i <= a_i x <= ru_i and a flag for rows whose activity a_i x is an integer at every
/// integer point (every column integer, every coefficient integral). A column-wise index of the
/// model rows serves the aggregation of c-MIR.
#include <span>
#include <vector>

#include "core/model.hpp"
#include "milp/cut.hpp"

namespace discern::milp {

class CutRows {
 public:
  explicit CutRows(const core::Model& model);

  void addCut(const Cut& cut);

  int size() const { return static_cast<int>(lower_.size()); }
  int numModelRows() const { return model_rows_; }
  int numColumns() const { return n_; }
  std::span<const int> cols(int i) const {
    return {index_.data() + start_[i], static_cast<std::size_t>(start_[i + 1] - start_[i])};
  }
  std::span<const double> values(int i) const {
    return {value_.data() + start_[i], static_cast<std::size_t>(start_[i + 1] - start_[i])};
  }
  double lower(int i) const { return lower_[i]; }
  double upper(int i) const { return upper_[i]; }
  bool integral(int i) const { return integral_[i] != 0; }
  bool isInteger(int col) const { return is_int_[col] != 0; }
  const std::vector<char>& integerColumns() const { return is_int_; }
  /// Model rows (not cuts) with a nonzero in column j.
  std::span<const int> rowsOfColumn(int j) const {
    return {col_rows_.data() + col_start_[j],
            static_cast<std::size_t>(col_start_[j + 1] - col_start_[j])};
  }
  /// a_i x.
  double activity(int i, const std::vector<double>& x) const;
  /// Column j of the whole row system (model rows and cuts), as (row, value) pairs.
  void column(int j, std::vector<int>& rows, std::vector<double>& values) const;

 private:
  void appendRow(std::span<const int> cols, std::span<const double> values, double lower,
                 double upper);

  int n_ = 0;
  int model_rows_ = 0;
  std::vector<char> is_int_;
  std::vector<int> start_{0}, index_;
  std::vector<double> value_, lower_, upper_;
  std::vector<char> integral_;
  std::vector<int> col_start_, col_rows_;
  core::SparseMatrix model_cols_;             ///< column-wise model rows
  std::vector<std::vector<std::pair<int, double>>> cut_cols_;  ///< column-wise cut entries
};

}  // namespace discern::milp
