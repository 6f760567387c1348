// discern.LpSolver: an lp::Solver kept between solves (warm starts after bound or cost
// changes), its basis, and for small LPs the rows of B^{-1} and of the simplex tableau.
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "core/error.hpp"
#include "lp/solver.hpp"
#include "python/bindings.hpp"
#include "python/interruptible_call.hpp"
#include "python/iteration_callback.hpp"
#include "python/model_binding.hpp"
#include "python/numpy_arrays.hpp"
#include "python/solve_options.hpp"
#include "python/solve_result.hpp"

namespace discern::python {

using namespace pybind11::literals;

namespace {

/// B^{-1} is formed densely: m^2 doubles and an O(m^3) LU.
constexpr int kMaxDenseRows = 2000;

/// The basic variables in increasing order: columns j < n, then the logicals n + i.
std::vector<int> basicVariables(const lp::Basis& basis, int n, int m) {
  std::vector<int> basic;
  for (int j = 0; j < n && j < static_cast<int>(basis.columns.size()); ++j)
    if (basis.columns[j] == lp::BasisStatus::Basic) basic.push_back(j);
  for (int i = 0; i < m && i < static_cast<int>(basis.rows.size()); ++i)
    if (basis.rows[i] == lp::BasisStatus::Basic) basic.push_back(n + i);
  return basic;
}

/// The basis matrix B of the computational form [A I] (x, s) = 0, s = -A x (lp/simplex_state.hpp):
/// the columns of the basic variables in increasing order, columns j of A first, then the
/// logicals' unit columns e_i. Its LU is computed on first use after each change.
class DenseBasis {
 public:
  DenseBasis(const core::Model& model, const lp::Basis& basis) {
    const int n = model.numColumns(), m = model.numRows();
    if (m > kMaxDenseRows)
      throw core::InputError({}, 0, "binv_row", "B^-1 is formed densely, for LPs of at most " +
                                                     std::to_string(kMaxDenseRows) + " rows");
    basic_ = basicVariables(basis, n, m);
    if (static_cast<int>(basic_.size()) != m)
      throw core::InputError({}, 0, "basis", std::to_string(basic_.size()) + " basic variables for " +
                                                 std::to_string(m) + " rows (solve first)");
    const core::SparseMatrix& a = model.matrix();
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, m);
    for (int k = 0; k < m; ++k) {
      const int v = basic_[k];
      if (v >= n) {
        b(v - n, k) = 1.0;
        continue;
      }
      for (int p = a.start[v]; p < a.start[v + 1]; ++p) b(a.index[p], k) = a.value[p];
    }
    lu_.compute(b);
  }

  /// Row r of B^{-1}: the solution z of B^T z = e_r (BTRAN).
  Eigen::VectorXd binvRow(int r) const {
    const Eigen::Index m = static_cast<Eigen::Index>(basic_.size());
    if (r < 0 || r >= m) throw core::InputError({}, 0, "i", "basis position " + std::to_string(r) + " out of range");
    Eigen::VectorXd e = Eigen::VectorXd::Zero(m);
    e(r) = 1.0;
    return lu_.transpose().solve(e);
  }

 private:
  std::vector<int> basic_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

class LpSolverBinding {
 public:
  LpSolverBinding(const py::handle& model_or_path, const py::kwargs& kwargs)
      : model_(*modelArgument(model_or_path)), options_(parseSolveOptions(kwargs, "LpSolver")) {
    solver_ = lp::Solver(options_.lp);
    solver_.load(model_);
  }

  py::object solve(const py::handle& time_limit, bool verify) {
    InterruptibleCall call;
    const LogLevelScope level(options_.log_level);
    lp::Options& o = solver_.options();
    o.time_limit = timeLimitOf(time_limit);
    o.interrupt = &call.flag();
    o.on_iteration = options_.on_iteration.is_none() ? nullptr : iterationCallback(options_.on_iteration, call, model_);
    auto work = [&] { return solver_.solve(); };
    lp::Result r;
    try {
      r = call.run(work);
    } catch (...) {
      o.interrupt = nullptr;
      o.on_iteration = nullptr;
      throw;
    }
    o.interrupt = nullptr;  // the flag and the callable live for this call only
    o.on_iteration = nullptr;
    dense_.reset();
    SolveResult out = resultOf(model_, r);
    if (verify) setVerification(out, verifyLp(model_, r));
    py::object result = py::cast(std::move(out));
    if (call.hasPendingError()) call.raisePending(result);
    return result;
  }

  py::dict basis() const {
    const lp::Basis b = solver_.basis();
    py::dict d = basisDict(b);
    d["basic"] = toIntArray(basicVariables(b, model_.numColumns(), model_.numRows()));
    return d;
  }

  py::array_t<double> binvRow(int r) { return toArray(dense().binvRow(r)); }

  /// Row r of the tableau B^{-1} [A I]: z^T A for the columns, z for the logicals.
  py::array_t<double> tableauRow(int r) {
    const Eigen::VectorXd z = dense().binvRow(r);
    const std::vector<double> zv(z.data(), z.data() + z.size());
    std::vector<double> row(static_cast<std::size_t>(model_.numColumns()), 0.0);
    model_.matrix().transposeMultiplyAdd(zv, row);
    row.insert(row.end(), zv.begin(), zv.end());
    return toArray(row);
  }

  void setColumnBounds(int j, double lower, double upper) {
    model_.setColumnBounds(j, lower, upper);
    solver_.setColumnBounds(j, lower, upper);
  }
  void setRowBounds(int i, double lower, double upper) {
    model_.setRowBounds(i, lower, upper);
    solver_.setRowBounds(i, lower, upper);
  }
  void setCost(int j, double cost) {
    model_.setCost(j, cost);
    solver_.setCost(j, cost);
  }

  const core::Model& model() const { return model_; }

 private:
  const DenseBasis& dense() {
    if (!dense_) dense_.emplace(model_, solver_.basis());
    return *dense_;
  }

  core::Model model_;  ///< the loaded model with every change since (for verify and B)
  SolveOptions options_;
  lp::Solver solver_;
  std::optional<DenseBasis> dense_;
};

}  // namespace

void bindLpSolver(py::module_& m) {
  py::class_<LpSolverBinding>(m, "LpSolver", R"doc(
An LP solver kept between solves: change bounds or costs and solve again from the last basis
(a warm start). A model with integer columns is solved as its LP relaxation.

    s = discern.LpSolver(model, presolve=False)
    r = s.solve()
    s.basis()        # {"columns": [...], "rows": [...], "basic": array of basic variables}
    s.binv_row(0)    # row 0 of B^-1
    s.set_column_bounds(0, 0.0, 1.0); r = s.solve()

Variables are numbered as in the computational form [A I] (x, s) = 0 with s = -A x: j < n is
column j, n + i the logical of row i, whose column in B is the unit vector e_i. The basic
variables are ordered by that number; binv_row(r) and tableau_row(r) refer to position r in
that order. Options as in discern.solve (LP options only).)doc")
      .def(py::init<const py::handle&, const py::kwargs&>(), "model"_a)
      .def("solve", &LpSolverBinding::solve, "time_limit"_a = py::none(), "verify"_a = false,
           "Solves from the current basis (the slack basis at first); returns a SolveResult.")
      .def("basis", &LpSolverBinding::basis,
           "the status of every column and row, and the basic variables in increasing order")
      .def("binv_row", &LpSolverBinding::binvRow, "r"_a,
           "row r of B^-1 (BTRAN of e_r), for LPs of at most 2000 rows")
      .def("tableau_row", &LpSolverBinding::tableauRow, "r"_a,
           "row r of the simplex tableau B^-1 [A I] (n + m entries)")
      .def("set_column_bounds", &LpSolverBinding::setColumnBounds, "j"_a, "lower"_a, "upper"_a)
      .def("set_row_bounds", &LpSolverBinding::setRowBounds, "i"_a, "lower"_a, "upper"_a)
      .def("set_cost", &LpSolverBinding::setCost, "j"_a, "cost"_a)
      .def_property_readonly("model", [](const LpSolverBinding& s) { return s.model(); },
                             "a copy of the model with the changes made so far");
}

}  // namespace discern::python
