// Temporary: the simplex is being written; this file is replaced by the real driver.
#include "lp/solver.hpp"

namespace discern::lp {
struct Solver::Impl {
  Options options;
  core::Model model;
};
Solver::Solver(Options options) : impl_(std::make_unique<Impl>()) { impl_->options = options; }
Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;
Options& Solver::options() { return impl_->options; }
void Solver::load(const core::Model& model) { impl_->model = model; }
Result Solver::solve() { return {}; }
void Solver::setColumnBounds(int, double, double) {}
void Solver::setRowBounds(int, double, double) {}
void Solver::setCost(int, double) {}
int Solver::addRow(double, double, const std::vector<int>&, const std::vector<double>&) { return 0; }
void Solver::setBasis(const Basis&) {}
Basis Solver::basis() const { return {}; }
Result solve(const core::Model& model, const Options& options) {
  Solver s(options);
  s.load(model);
  return s.solve();
}
}  // namespace discern::lp
