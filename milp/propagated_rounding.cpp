#include "milp/propagated_rounding.hpp"

namespace discern::milp {

std::optional<double> PropagatedRounding::fix(int j, double xj) {
  const double near = nearest(xj, lo_[j], up_[j]);
  const double other = near > xj ? near - 1.0 : near + 1.0;  // the other side of x_j
  for (const double v : {near, other}) {
    if (v < lo_[j] || v > up_[j]) continue;
    changed_.assign(1, j);
    lo_[j] = up_[j] = v;
    seed_[0] = j;
    const bool ok = propagator_.propagate(lo_, up_, seed_, false, changed_) ==
                    DomainPropagator::Outcome::Feasible;
    for (const int c : changed_) {  // keep the copy, or undo the step
      if (ok) lo_kept_[c] = lo_[c], up_kept_[c] = up_[c];
      else lo_[c] = lo_kept_[c], up_[c] = up_kept_[c];
    }
    if (ok) return v;
  }
  return std::nullopt;
}

}  // namespace discern::milp
