#pragma once
/// \file round_and_resolve.hpp
/// A primal heuristic: round the integer columns of an LP solution one after the other, most
/// decided first, each followed by domain propagation; settle every SOS on its heaviest member
/// (pair); then re-solve the LP over the continuous columns that are left (the LP-based
/// completion of a rounding; cf. Berthold 2006, "Primal heuristics for mixed integer programs",
/// and the fix-and-propagate heuristics of SCIP).
///
/// Where fractional diving (heuristics.hpp) fixes one column per LP solve, this fixes all of
/// them with one LP: on mode-selection problems whose LP relaxation already puts most binaries
/// at 0 or 1 (the T-detectability MILPs of discrimination/: a few hundred fractional region
/// binaries among thousands), the nearest rounding is often a consistent mode sequence, and the
/// one LP re-solve then finds the continuous states that go with it, or shows there are none.
///
///   fix the integral columns of x where they are, propagate once;
///   for the fractional columns j by increasing |x_j - round(x_j)|, unless propagation fixed it:
///       x_j := round(x_j) clamped to the current [lo_j, up_j]; propagate;
///       if the domains become empty: undo, take the integer on the other side of x_j instead;
///       if that is empty too: give up;
///   SOS-1: all members but the largest |x_k| := 0;  SOS-2: all but the largest adjacent pair;
///   propagate; re-solve the LP with those bounds (warm, within iteration_limit).
/// A step costs the bound changes it makes (a failed one is undone column by column), and the
/// one-at-a-time roundings stop once their propagation has read Options::round_and_resolve_work
/// coefficients (counted, so the outcome does not depend on the machine's speed or load), or
/// at the time limit.
/// Propagation is sound, so when the plain nearest rounding has a continuous completion, no
/// step is ever undone and that rounding is what gets solved. The result is a candidate only:
/// the caller verifies it (incumbent_check.hpp).
#include <cstdint>
#include <optional>
#include <vector>

#include "milp/heuristics.hpp"

namespace discern::milp {

/// Leaves the LP with changed bounds and basis, like fractionalDive: the caller restores both.
std::optional<std::vector<double>> roundAndResolve(DiveContext& ctx, std::vector<double> lo,
                                                   std::vector<double> up,
                                                   const std::vector<double>& x,
                                                   std::int64_t iteration_limit);

}  // namespace discern::milp
