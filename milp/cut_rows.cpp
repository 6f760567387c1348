#include "milp/cut_rows.hpp"

#include <cmath>

namespace discern::milp {

CutRows::CutRows(const core::Model& model)
    : n_(model.numColumns()),
      model_rows_(model.numRows()),
      is_int_(n_, 0),
      model_cols_(model.matrix()),
      cut_cols_(n_) {
  for (int j = 0; j < n_; ++j) is_int_[j] = model.types()[j] == core::VarType::Integer;
  const core::SparseMatrix rows = model.matrix().transposed();
  for (int i = 0; i < model_rows_; ++i) {
    const std::size_t b = rows.start[i], e = rows.start[i + 1];
    appendRow({rows.index.data() + b, e - b}, {rows.value.data() + b, e - b}, model.rowLower()[i],
              model.rowUpper()[i]);
  }
  col_start_ = model_cols_.start;
  col_rows_ = model_cols_.index;
}

void CutRows::appendRow(std::span<const int> cols, std::span<const double> values, double lower,
                        double upper) {
  bool integral = true;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    index_.push_back(cols[k]);
    value_.push_back(values[k]);
    integral = integral && is_int_[cols[k]] && values[k] == std::round(values[k]);
  }
  start_.push_back(static_cast<int>(index_.size()));
  lower_.push_back(lower);
  upper_.push_back(upper);
  integral_.push_back(integral ? 1 : 0);
}

void CutRows::addCut(const Cut& cut) {
  const int i = size();
  appendRow(cut.cols, cut.values, -core::kInf, cut.upper);
  for (std::size_t k = 0; k < cut.cols.size(); ++k)
    cut_cols_[cut.cols[k]].push_back({i, cut.values[k]});
}

double CutRows::activity(int i, const std::vector<double>& x) const {
  double a = 0.0;
  for (int k = start_[i]; k < start_[i + 1]; ++k) a += value_[k] * x[index_[k]];
  return a;
}

void CutRows::column(int j, std::vector<int>& rows, std::vector<double>& values) const {
  rows.clear();
  values.clear();
  for (int k = model_cols_.start[j]; k < model_cols_.start[j + 1]; ++k) {
    rows.push_back(model_cols_.index[k]);
    values.push_back(model_cols_.value[k]);
  }
  for (const auto& [i, v] : cut_cols_[j]) {
    rows.push_back(i);
    values.push_back(v);
  }
}

}  // namespace discern::milp
