#pragma once
/// \file model.hpp
/// `Model`: the one language between the modelling side (abstraction, discrimination) and the
/// solving side (lp, milp). An LP or MILP in the form
///
///     min/max  c^T x + c0
///     s.t.     row_lower <= A x <= row_upper
///              col_lower <=  x  <= col_upper,   x_j integer for j in I,   SOS-1/SOS-2 sets,
///              indicator constraints  z = v  =>  lower <= a x <= upper  (z binary).
///
/// \code
///   using namespace discern::core;
///   Model m;
///   int x = m.addColumn("x", 0.0, kInf, 1.0);
///   int y = m.addColumn("y", 0.0, 4.0, 2.0, VarType::Integer);
///   m.addRow("c1", 1.0, kInf, {x, y}, {1.0, 1.0});     // x + y >= 1
///   m.addSos(SosType::One, "s", {x, y}, {1.0, 2.0});   // at most one of x, y nonzero
///   const SparseMatrix& a = m.matrix();                 // CSC, rows x columns
/// \endcode
/// Every mutator validates its input (NaN, lower > upper, unknown indices) and throws
/// `InputError`.
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/name_index.hpp"
#include "core/sparse_matrix.hpp"

namespace discern::core {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

enum class ObjectiveSense { Minimize, Maximize };
enum class VarType { Continuous, Integer };
enum class SosType { One = 1, Two = 2 };

/// A special ordered set: type 1, at most one member nonzero; type 2, at most two, adjacent in
/// the order of the weights.
struct SosSet {
  SosType type = SosType::One;
  std::string name;
  std::vector<int> columns;
  std::vector<double> weights;  ///< strictly increasing after validation order; same size as columns
  int priority = 0;
};

/// An indicator constraint: when the binary column `binary` takes `active_value` (0 or 1),
///     lower <= sum_k values[k] x_{columns[k]} <= upper
/// must hold; for the other value the row is not imposed (CPLEX LP format: `c: z = 1 -> x + y
/// <= 3`; MPS: a row named in the INDICATORS section).
struct IndicatorConstraint {
  std::string name;
  int binary = -1;
  int active_value = 1;
  double lower = -kInf;
  double upper = kInf;
  std::vector<int> columns;
  std::vector<double> values;
};

class Model {
 public:
  // ---- building -------------------------------------------------------------------------
  /// Adds a column; returns its index. Throws on NaN, lower > upper, lower = +inf, upper = -inf.
  int addColumn(std::string name, double lower, double upper, double cost,
                VarType type = VarType::Continuous);
  /// Adds a row lower <= sum_k values[k] x_{cols[k]} <= upper; returns its index.
  int addRow(std::string name, double lower, double upper, std::span<const int> cols = {},
             std::span<const double> values = {});
  int addRow(std::string name, double lower, double upper, std::initializer_list<int> cols,
             std::initializer_list<double> values) {
    return addRow(std::move(name), lower, upper, std::span<const int>(cols.begin(), cols.size()),
                  std::span<const double>(values.begin(), values.size()));
  }
  /// Adds (or accumulates into) the coefficient A(row, col).
  void addCoefficient(int row, int col, double value);
  /// Adds an SOS set; weights must be finite and distinct, columns distinct.
  int addSos(SosType type, std::string name, std::vector<int> columns, std::vector<double> weights,
             int priority = 0);

  /// Adds an indicator constraint (binary -> row). `binary` must be an integer column with
  /// bounds inside [0, 1]; active_value 0 or 1; the name must differ from every row's and
  /// indicator's name. Returns its index.
  int addIndicator(std::string name, int binary, int active_value, double lower, double upper,
                   std::vector<int> columns, std::vector<double> values);

  void setName(std::string name) { name_ = std::move(name); }
  void setSense(ObjectiveSense sense) { sense_ = sense; }
  void setObjectiveConstant(double c0);
  void setObjectiveName(std::string name) { objective_name_ = std::move(name); }
  void setCost(int col, double cost);
  void setColumnBounds(int col, double lower, double upper);
  void setRowBounds(int row, double lower, double upper);
  void setType(int col, VarType type);

  // ---- reading --------------------------------------------------------------------------
  const std::string& name() const { return name_; }
  const std::string& objectiveName() const { return objective_name_; }
  ObjectiveSense sense() const { return sense_; }
  double objectiveConstant() const { return objective_constant_; }
  int numColumns() const { return static_cast<int>(col_lower_.size()); }
  int numRows() const { return static_cast<int>(row_lower_.size()); }
  int numIntegers() const;
  bool isMip() const { return numIntegers() > 0 || !sos_.empty() || !indicators_.empty(); }

  const std::vector<double>& colLower() const { return col_lower_; }
  const std::vector<double>& colUpper() const { return col_upper_; }
  const std::vector<double>& cost() const { return cost_; }
  const std::vector<VarType>& types() const { return type_; }
  const std::vector<double>& rowLower() const { return row_lower_; }
  const std::vector<double>& rowUpper() const { return row_upper_; }
  const std::vector<std::string>& columnNames() const { return col_names_.names(); }
  const std::vector<std::string>& rowNames() const { return row_names_.names(); }
  const std::vector<SosSet>& sosSets() const { return sos_; }
  const std::vector<IndicatorConstraint>& indicators() const { return indicators_; }

  /// The constraint matrix in CSC form (rows x columns); built on first use after a change.
  const SparseMatrix& matrix() const;

  /// Index of the column or row with this name (a string_view: readers pass pieces of a line).
  std::optional<int> findColumn(std::string_view name) const;
  std::optional<int> findRow(std::string_view name) const;

  /// Objective value c^T x + c0 of a point (in the model's own sense).
  double objectiveValue(std::span<const double> x) const;

  /// The LP relaxation: the same columns (names, bounds, costs), rows, objective and sense,
  /// with every column continuous and without the SOS sets and the indicator constraints
  /// (an indicator constrains nothing once its binary may take any value in [0, 1]).
  Model relaxation() const;

 private:
  void checkColumn(int col) const;
  void checkRow(int row) const;

  std::string name_;
  std::string objective_name_ = "obj";
  ObjectiveSense sense_ = ObjectiveSense::Minimize;
  double objective_constant_ = 0.0;

  std::vector<double> col_lower_, col_upper_, cost_;
  std::vector<VarType> type_;
  NameIndex col_names_;

  std::vector<double> row_lower_, row_upper_;
  NameIndex row_names_;

  std::vector<Triplet> entries_;
  std::vector<SosSet> sos_;
  std::vector<IndicatorConstraint> indicators_;
  NameIndex indicator_names_;  // the same names as indicators_[k].name, for lookups

  mutable SparseMatrix matrix_;
  mutable bool matrix_valid_ = true;
};

}  // namespace discern::core
