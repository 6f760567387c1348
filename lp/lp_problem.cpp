#include "lp/lp_problem.hpp"

namespace discern::lp {

LpProblem LpProblem::fromModel(const core::Model& model) {
  LpProblem p;
  p.a = model.matrix();
  p.cost = model.cost();
  p.offset = model.objectiveConstant();
  if (model.sense() == core::ObjectiveSense::Maximize) {
    for (double& c : p.cost) c = -c;
    p.offset = -p.offset;
  }
  p.col_lower = model.colLower();
  p.col_upper = model.colUpper();
  p.row_lower = model.rowLower();
  p.row_upper = model.rowUpper();
  return p;
}

}  // namespace discern::lp
