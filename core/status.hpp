#pragma once
/// \file status.hpp
/// The outcome of a solve, shared by the LP and MILP engines.
#include <string_view>

namespace discern::core {

enum class Status {
  NotSolved,
  Optimal,           ///< proven optimal (LP: primal and dual feasible; MILP: gap closed)
  Feasible,          ///< MILP feasibility mode: a verified feasible point
  Infeasible,        ///< proven infeasible (LP: Farkas ray; MILP: whole tree explored)
  Unbounded,         ///< proven unbounded (primal feasible point and a primal ray)
  DualInfeasible,    ///< no dual feasible point; primal status not decided
  IterationLimit,
  TimeLimit,
  NodeLimit,
  Interrupted,
  NumericalTrouble,
};

constexpr std::string_view toString(Status s) {
  switch (s) {
    case Status::NotSolved: return "not_solved";
    case Status::Optimal: return "optimal";
    case Status::Feasible: return "feasible";
    case Status::Infeasible: return "infeasible";
    case Status::Unbounded: return "unbounded";
    case Status::DualInfeasible: return "dual_infeasible";
    case Status::IterationLimit: return "iteration_limit";
    case Status::TimeLimit: return "time_limit";
    case Status::NodeLimit: return "node_limit";
    case Status::Interrupted: return "interrupted";
    case Status::NumericalTrouble: return "numerical_trouble";
  }
  return "unknown";
}

/// True for the statuses that stop at a limit rather than at a proven answer.
constexpr bool isLimit(Status s) {
  return s == Status::IterationLimit || s == Status::TimeLimit || s == Status::NodeLimit ||
         s == Status::Interrupted;
}

}  // namespace discern::core
