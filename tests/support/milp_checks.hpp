#pragma once
/// \file milp_checks.hpp
/// Test-only: the check of a MILP answer on the original model by the independent point check
/// (milp/point_check.hpp, which shares no code with the branch and bound): bounds, rows,
/// integrality, SOS sets, indicators, the reported objective recomputed and the reported bound
/// on the right side of it; and a solve at the reference optimum of OPTIMA.txt.
///
/// \code
///   const milp::Result r = milp::solve(model, options);
///   REQUIRE(r.status == core::Status::Optimal);
///   test::requireVerified(model, r);
/// \endcode
#include <catch2/catch.hpp>

#include <span>
#include <string>

#include "core/model.hpp"
#include "milp/branch_and_bound.hpp"
#include "milp/point_check.hpp"
#include "tests/support/test_data.hpp"

namespace discern::test {

/// The result has a point, and the point, its objective and the bound pass the point check.
inline void requireVerified(const core::Model& model, const milp::Result& result) {
  REQUIRE(result.has_solution);
  const milp::PointCheckReport check =
      milp::checkPoint(model, result.x, result.objective, result.bound);
  INFO(check.summary());
  REQUIRE(check.ok);
}

/// Feasibility mode (milp::Options::feasibility_mode) stops at a point that passes the check.
inline void requireFeasibilityModePoint(const core::Model& model) {
  milp::Options options;
  options.feasibility_mode = true;
  const milp::Result result = milp::solve(model, options);
  REQUIRE(result.status == core::Status::Feasible);
  requireVerified(model, result);
}

/// A point alone (a heuristic's, a construction's) passes the point check.
inline bool pointHolds(const core::Model& model, std::span<const double> x) {
  const milp::PointCheckReport check = milp::checkPoint(model, x);
  UNSCOPED_INFO(check.summary());
  return check.ok;
}

/// The result agrees with an independent enumeration that found a point (`feasible`) with the
/// optimum `optimum`, or none: infeasible without a point, or optimal at that optimum (absolute
/// 1e-6) with a verified point.
inline void requireAgreesWithEnumeration(const core::Model& model, const milp::Result& result,
                                         bool feasible, double optimum) {
  if (!feasible) {
    REQUIRE(result.status == core::Status::Infeasible);
    REQUIRE_FALSE(result.has_solution);
    return;
  }
  REQUIRE(result.status == core::Status::Optimal);
  requireVerified(model, result);
  REQUIRE(result.objective == Approx(optimum).margin(1e-6));
}

/// `model` solved with `options`: optimal, verified, and within 1e-6 (relative to
/// max(1, |ref|)) of the reference optimum. Returns the result for further checks.
inline milp::Result checkSolveAtReference(const std::string& name, const core::Model& model,
                                          const milp::Options& options,
                                          const ReferenceOptimum& reference) {
  const milp::Result r = milp::solve(model, options);
  INFO(name << ": " << core::toString(r.status) << ", nodes " << r.nodes << ", " << r.seconds
            << " s, objective " << r.objective << ", reference " << reference.value);
  REQUIRE(r.status == core::Status::Optimal);
  requireVerified(model, r);
  CHECK(relativeError(r.objective, reference.of(model.objectiveConstant())) <= 1e-6);
  return r;
}

/// MIPLIB 3 instance `name` (its model `model`) solved at its proven optimum of OPTIMA.txt.
inline milp::Result checkMiplibSolve(const std::string& name, const core::Model& model,
                                     const milp::Options& options) {
  const ReferenceOptimum& reference = miplibOptima().at(name);
  REQUIRE(reference.proven);
  return checkSolveAtReference(name, model, options, reference);
}

}  // namespace discern::test
