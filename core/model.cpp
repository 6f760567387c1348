#include "core/model.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.hpp"

namespace discern::core {
namespace {
// The field text ("column 'x'") is built only when there is an error: checkBounds runs for
// every row and column a reader adds, and the string would almost always be thrown away.
void checkBounds(const char* what, const std::string& name, double lower, double upper) {
  const auto field = [&] { return std::string(what) + " '" + name + "'"; };
  if (std::isnan(lower) || std::isnan(upper)) throw InputError({}, 0, field(), "bound is NaN");
  if (lower > upper)
    throw InputError({}, 0, field(),
                     "lower bound " + std::to_string(lower) + " exceeds upper bound " +
                         std::to_string(upper));
  if (lower == kInf || upper == -kInf)
    throw InputError({}, 0, field(), "lower bound +inf or upper bound -inf");
}
void checkFinite(const char* what, const std::string& name, double v) {
  if (!std::isfinite(v))
    throw InputError({}, 0, std::string(what) + " '" + name + "'", "value is not finite");
}
}  // namespace

int Model::addColumn(std::string name, double lower, double upper, double cost, VarType type) {
  const int j = numColumns();
  if (name.empty()) name = "C" + std::to_string(j);
  checkBounds("column", name, lower, upper);
  checkFinite("cost of column", name, cost);
  if (col_names_.add(name) < 0)
    throw InputError({}, 0, "column '" + name + "'", "duplicate column name");
  col_lower_.push_back(lower);
  col_upper_.push_back(upper);
  cost_.push_back(cost);
  type_.push_back(type);
  matrix_valid_ = false;
  return j;
}

int Model::addRow(std::string name, double lower, double upper, std::span<const int> cols,
                  std::span<const double> values) {
  const int i = numRows();
  if (name.empty()) name = "R" + std::to_string(i);
  checkBounds("row", name, lower, upper);
  if (cols.size() != values.size())
    throw InputError({}, 0, "row '" + name + "'", "index and value lists differ in length");
  for (std::size_t k = 0; k < cols.size(); ++k) {
    checkColumn(cols[k]);
    checkFinite("coefficient in row", name, values[k]);
  }
  if (indicator_names_.contains(name) || row_names_.add(name) < 0)
    throw InputError({}, 0, "row '" + name + "'", "duplicate row name");
  row_lower_.push_back(lower);
  row_upper_.push_back(upper);
  for (std::size_t k = 0; k < cols.size(); ++k) entries_.push_back({i, cols[k], values[k]});
  matrix_valid_ = false;
  return i;
}

void Model::addCoefficient(int row, int col, double value) {
  checkRow(row);
  checkColumn(col);
  checkFinite("coefficient in row", rowNames()[row], value);
  entries_.push_back({row, col, value});
  matrix_valid_ = false;
}

int Model::addSos(SosType type, std::string name, std::vector<int> columns,
                  std::vector<double> weights, int priority) {
  if (name.empty()) name = "SOS" + std::to_string(sos_.size());
  const std::string field = "SOS '" + name + "'";
  if (columns.size() != weights.size())
    throw InputError({}, 0, field, "member and weight lists differ in length");
  std::set<int> seen;
  std::set<double> seen_w;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    checkColumn(columns[k]);
    if (!seen.insert(columns[k]).second) throw InputError({}, 0, field, "repeated member");
    if (!std::isfinite(weights[k])) throw InputError({}, 0, field, "weight is not finite");
    if (!seen_w.insert(weights[k]).second) throw InputError({}, 0, field, "repeated weight");
  }
  sos_.push_back({type, std::move(name), std::move(columns), std::move(weights), priority});
  return static_cast<int>(sos_.size()) - 1;
}

int Model::addIndicator(std::string name, int binary, int active_value, double lower,
                        double upper, std::vector<int> columns, std::vector<double> values) {
  const int k = static_cast<int>(indicators_.size());
  if (name.empty()) name = "IND" + std::to_string(k);
  const std::string field = "indicator '" + name + "'";
  checkBounds("indicator", name, lower, upper);
  if (binary < 0 || binary >= numColumns())
    throw InputError({}, 0, field, "unknown indicator column " + std::to_string(binary));
  if (type_[binary] != VarType::Integer || col_lower_[binary] < 0.0 || col_upper_[binary] > 1.0)
    throw InputError({}, 0, field,
                     "indicator column '" + columnNames()[binary] + "' is not binary");
  if (active_value != 0 && active_value != 1)
    throw InputError({}, 0, field, "active value " + std::to_string(active_value) + " is not 0 or 1");
  if (columns.size() != values.size())
    throw InputError({}, 0, field, "index and value lists differ in length");
  std::set<int> seen;
  for (std::size_t q = 0; q < columns.size(); ++q) {
    checkColumn(columns[q]);
    checkFinite("coefficient in indicator", name, values[q]);
    if (!seen.insert(columns[q]).second) throw InputError({}, 0, field, "repeated column");
  }
  if (row_names_.contains(name) || indicator_names_.add(name) < 0)
    throw InputError({}, 0, field, "duplicate row or indicator name");
  indicators_.push_back({std::move(name), binary, active_value, lower, upper, std::move(columns),
                         std::move(values)});
  return k;
}

void Model::setObjectiveConstant(double c0) {
  checkFinite("objective constant", objective_name_, c0);
  objective_constant_ = c0;
}
void Model::setCost(int col, double cost) {
  checkColumn(col);
  checkFinite("cost of column", columnNames()[col], cost);
  cost_[col] = cost;
}
void Model::setColumnBounds(int col, double lower, double upper) {
  checkColumn(col);
  checkBounds("column", columnNames()[col], lower, upper);
  col_lower_[col] = lower;
  col_upper_[col] = upper;
}
void Model::setRowBounds(int row, double lower, double upper) {
  checkRow(row);
  checkBounds("row", rowNames()[row], lower, upper);
  row_lower_[row] = lower;
  row_upper_[row] = upper;
}
void Model::setType(int col, VarType type) {
  checkColumn(col);
  type_[col] = type;
}

int Model::numIntegers() const {
  int n = 0;
  for (VarType t : type_) n += (t == VarType::Integer);
  return n;
}

const SparseMatrix& Model::matrix() const {
  if (!matrix_valid_ || matrix_.cols != numColumns() || matrix_.rows != numRows()) {
    matrix_ = SparseMatrix::fromTriplets(numRows(), numColumns(), entries_);
    matrix_valid_ = true;
  }
  return matrix_;
}

std::optional<int> Model::findColumn(std::string_view name) const {
  const int j = col_names_.find(name);
  if (j < 0) return std::nullopt;
  return j;
}
std::optional<int> Model::findRow(std::string_view name) const {
  const int i = row_names_.find(name);
  if (i < 0) return std::nullopt;
  return i;
}

double Model::objectiveValue(std::span<const double> x) const {
  double v = objective_constant_;
  for (int j = 0; j < numColumns(); ++j) v += cost_[j] * x[j];
  return v;
}

Model Model::relaxation() const {
  Model lp = *this;
  std::fill(lp.type_.begin(), lp.type_.end(), VarType::Continuous);
  lp.sos_.clear();
  lp.indicators_.clear();
  lp.indicator_names_ = NameIndex{};
  return lp;
}

void Model::checkColumn(int col) const {
  if (col < 0 || col >= numColumns())
    throw InputError({}, 0, "column index", "unknown column " + std::to_string(col));
}
void Model::checkRow(int row) const {
  if (row < 0 || row >= numRows())
    throw InputError({}, 0, "row index", "unknown row " + std::to_string(row));
}

}  // namespace discern::core
