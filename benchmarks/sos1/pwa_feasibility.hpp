#pragma once
/// \file pwa_feasibility.hpp
/// A seeded generator of piecewise-affine (PWA) system feasibility problems with SOS-1
/// switching, the shape of the discrimination MILPs: states x_t in [-B, B]^d (t = 0..T),
/// regions i = 1..R that partition the first state coordinate into intervals [g_{i-1}, g_i],
/// region dynamics x_{t+1} = A_i x_t + b_i within +-eps, and for every step one active region:
///     sum_i a_{i,t} = 1,   a_{i,t} binary,
///     g_{i-1} <= x_{t,1} - u_{i,t} <= g_i,                         SOS-1 {a_{i,t}, u_{i,t}}
///     b_{i,k} - eps <= x_{t+1,k} - (A_i x_t)_k - s_{i,t,k} <= b_{i,k} + eps,  SOS-1 {a_{i,t}, s_{i,t,k}}
/// with free slacks u, s: a_{i,t} = 1 forces them to zero (region i's guard and dynamics hold),
/// a_{i,t} = 0 leaves them free (the rows are void). The objective is zero: feasibility.
/// The final state must lie in a target box:
///   Reach       around the end of a simulated trajectory (feasible by construction),
///   Random      around a random point (the answer is not known in advance),
///   Unreachable x_{T,1} >= 0.95 B, while ||row 1 of A_i||_1 <= 0.6 and |b_{i,1}| <= 0.3 B bound
///               every reachable x_{T,1} by 0.9 B + eps (infeasible by construction).
#include <cstdint>
#include <string>

#include "core/model.hpp"

namespace discern::bench {

enum class PwaTarget { Reach, Random, Unreachable };

struct PwaSpec {
  int regions = 3;
  int steps = 10;
  int dim = 2;
  double box = 10.0;      ///< B
  double eps = 0.05;      ///< dynamics tolerance
  double target_radius = 0.5;
  PwaTarget target = PwaTarget::Reach;
  std::uint64_t seed = 1;
};

/// The model (columns x, then per step a, u, s); name "pwa_R{regions}_T{steps}_{target}_{seed}".
core::Model pwaFeasibility(const PwaSpec& spec);

std::string toString(PwaTarget t);

}  // namespace discern::bench
