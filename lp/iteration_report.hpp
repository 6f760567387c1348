#pragma once
/// \file iteration_report.hpp
/// The call of Options::on_iteration: one IterationInfo (lp_options.hpp) per simplex iteration,
/// filled from the simplex state after the iteration's update. The simplex loops call it only
/// when the hook is set, so an unset hook costs one test per iteration:
///
/// \code
///   ++budget_.iterations;
///   if (opt_.on_iteration)
///     reportIteration(opt_, s_, budget_.iterations, IterationInfo::Method::DualPhase2, q, leaving, step);
/// \endcode
#include <cstdint>

#include "lp/lp_options.hpp"
#include "lp/simplex_state.hpp"

namespace discern::lp {

/// Calls options.on_iteration with the objective c^T x + offset of the working costs and the
/// sum of the basic variables' bound violations, both O(n + m).
void reportIteration(const Options& options, const SimplexState& state, std::int64_t iteration,
                     IterationInfo::Method method, int entering, int leaving, double step);

}  // namespace discern::lp
