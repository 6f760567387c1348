#pragma once
/// \file final_lp_polish.hpp
/// The last step of a MILP solve with an incumbent: its continuous part re-solved from scratch.
///
/// Node LPs carry cuts and warm-started factors, and their tolerances (1e-7 on the scaled LP)
/// let an incumbent lean on a row by a few 1e-7; with a small row coefficient and a large cost
/// that moves the objective by more than the 1e-6 the answer is compared at (the differential
/// test found such a case: 3.5958152 reported, 3.5958229 true). So, as MIP solvers do with their
/// "final LP", every integer column is fixed at the incumbent's value, every SOS member that is
/// zero there is fixed at zero, and the LP over the remaining columns is solved by lp::solve on
/// the original model (no cuts; presolve, scaling, the unscaled re-check and the polish of
/// lp/solver.cpp). Its optimum is the exact best completion of the incumbent's integer part.
#include <optional>
#include <vector>

#include "core/model.hpp"

namespace discern::milp {

/// The re-solved point, or nothing if the fixed LP is not solved to optimality (then the
/// caller keeps x). The caller verifies the point (incumbent_check.hpp) before taking it.
std::optional<std::vector<double>> finalLpPolish(const core::Model& model,
                                                 const std::vector<double>& x,
                                                 double sos_zero_tol, double time_limit);

}  // namespace discern::milp
