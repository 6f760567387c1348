// The extension module discern._discern; python/discern/__init__.py re-exports it.
#include "python/bindings.hpp"

PYBIND11_MODULE(_discern, m) {
  m.doc() = "discern: LP and MILP solvers, data-driven abstraction and model discrimination "
            "(the compiled part of the discern package; docs/python.md)";
  namespace dp = discern::python;
  dp::bindErrors(m);
  dp::bindModel(m);
  dp::bindSolve(m);
  dp::bindLpSolver(m);
  dp::bindAbstraction(m);
  dp::bindInclusionModel(m);
  dp::bindDiscrimination(m);
  dp::bindIntent(m);
}
