#pragma once
/// \file solver.hpp
/// `lp::Solver`: the public entry to the LP engine (sparse bounded dual simplex, with a primal
/// simplex for clean-up and after objective changes).
///
/// \code
///   discern::core::Model model = discern::core::readMps("afiro.mps.gz");
///   discern::lp::Solver solver;                // default Options
///   solver.load(model);
///   discern::lp::Result r = solver.solve();
///   if (r.status == discern::core::Status::Optimal) { /* r.x, r.row_dual, r.objective */ }
///   // warm start: change a bound and solve again from the last basis
///   solver.setColumnBounds(0, 0.0, 1.0);
///   r = solver.solve();
/// \endcode
#include <memory>

#include "core/model.hpp"
#include "lp/lp_options.hpp"
#include "lp/lp_result.hpp"

namespace discern::lp {

class Solver {
 public:
  explicit Solver(Options options = {});
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;

  Options& options();

  /// Copies the LP part of the model (integrality and SOS sets are ignored).
  void load(const core::Model& model);

  /// Solves from the current basis (the slack basis after load()).
  Result solve();

  // ---- changes for warm starts (indices of the loaded model) ----------------------------
  void setColumnBounds(int col, double lower, double upper);
  void setRowBounds(int row, double lower, double upper);
  void setCost(int col, double cost);
  /// Appends a row; its logical enters the basis, so the current basis stays valid.
  int addRow(double lower, double upper, const std::vector<int>& cols,
             const std::vector<double>& values);
  /// One row for addRows: lower <= sum_k values[k] x_{cols[k]} <= upper.
  struct NewRow {
    double lower;
    double upper;
    std::vector<int> cols;
    std::vector<double> values;
  };
  /// Appends rows in one step (the matrix is rebuilt once); returns the index of the first.
  int addRows(const std::vector<NewRow>& rows);
  void setBasis(const Basis& basis);
  Basis basis() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot convenience: load and solve.
Result solve(const core::Model& model, const Options& options = {});

}  // namespace discern::lp
