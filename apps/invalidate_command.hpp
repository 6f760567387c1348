#pragma once
/// \file invalidate_command.hpp
/// `discern invalidate MODELS.json TRAJ.csv [--window T | --all-data] [--formulation F]
///  [--threads K] [--time-limit S] [--json] [--quiet]`: Algorithm 4 at every step of a measured
/// output trajectory (discrimination/invalidation.hpp): the flag of each model per step (1
/// consistent, 0 invalidated) with the reason of each 0 (inconsistent dynamics, or outside the
/// model's domain: Theorem 2 decides consistency only for data inside the domain), the status of
/// each step against each model's domain (inside, edge, outside: discrimination/domain_check.hpp)
/// and t_max, the step at which it was invalidated. TRAJ.csv has a
/// header naming the outputs (the model file's output names; other columns are ignored), one
/// row per step; an empty cell is an output not measured at that step.
#include <string>

#include "core/model.hpp"

namespace CLI {
class App;
}

namespace discern::apps {

struct InvalidateSettings {
  std::string models;
  std::string trajectory;
  int window = 10;
  bool all_data = false;
  std::string formulation = "auto";
  int threads = 0;
  double time_limit = core::kInf;  ///< seconds per MILP; +infinity: none
  bool json = false;
  bool quiet = false;
};

class InvalidateCommand {
 public:
  CLI::App* attach(CLI::App& app);
  int run() const;

 private:
  InvalidateSettings settings_;
};

}  // namespace discern::apps
