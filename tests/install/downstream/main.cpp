// Solves   max x + y   s.t.  x + 2y <= 4,  3x + y <= 6,  x, y >= 0
// through the installed discern::lp. The optimum is x = 1.6, y = 1.2, objective 2.8.
// Exit code 0 only if the solver reports "optimal" with that objective.
#include <cmath>
#include <cstdio>
#include <string>

#include "core/model.hpp"
#include "core/status.hpp"
#include "lp/solver.hpp"

int main() {
  using namespace discern;
  core::Model model;
  model.setName("downstream");
  model.setSense(core::ObjectiveSense::Maximize);
  const int x = model.addColumn("x", 0.0, core::kInf, 1.0);
  const int y = model.addColumn("y", 0.0, core::kInf, 1.0);
  model.addRow("c1", -core::kInf, 4.0, {x, y}, {1.0, 2.0});
  model.addRow("c2", -core::kInf, 6.0, {x, y}, {3.0, 1.0});

  const lp::Result result = lp::solve(model);
  const double expected = 2.8;
  std::printf("status %s, objective %.12g (expected %.12g), iterations %lld\n",
              std::string(core::toString(result.status)).c_str(), result.objective, expected,
              static_cast<long long>(result.iterations));
  if (result.status != core::Status::Optimal) return 1;
  if (std::abs(result.objective - expected) > 1e-9) return 1;
  if (result.x.size() != 2 || std::abs(result.x[x] - 1.6) > 1e-9 || std::abs(result.x[y] - 1.2) > 1e-9)
    return 1;
  return 0;
}
