#pragma once
/// \file small_intent.hpp
/// The options of a small `discern intent` run for tests: the built-in highway with `vehicles`
/// vehicles and `seed`, N = 2 only, T up to 60, 2 s per MILP, no figures.
///
/// \code
///   const IntentRun run = runIntentPipeline(discern::test::smallIntentOptions(out, 24, 3));
/// \endcode
#include <cstdint>
#include <string>

#include "apps/intent/intent_pipeline.hpp"

namespace discern::test {

inline apps::intent::IntentOptions smallIntentOptions(const std::string& out, int vehicles, std::uint64_t seed) {
  apps::intent::IntentOptions o;
  o.out = out;
  o.highway.vehicles = vehicles;
  o.seed = seed;
  o.regions = {2};
  o.t_max = 60;
  o.milp_time_limit = 2;
  o.figures = false;
  return o;
}

}  // namespace discern::test
