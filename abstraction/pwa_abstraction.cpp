#include "abstraction/pwa_abstraction.hpp"

namespace discern::abstraction {

void boxToHalfspaces(const Box& box, std::vector<double>& S, std::vector<double>& beta) {
  const int n = box.dim();
  S.assign(static_cast<std::size_t>(2 * n) * n, 0.0);
  beta.assign(2 * n, 0.0);
  for (int k = 0; k < n; ++k) {
    S[static_cast<std::size_t>(k) * n + k] = 1.0;
    beta[k] = box.hi[k];
    S[static_cast<std::size_t>(n + k) * n + k] = -1.0;
    beta[n + k] = -box.lo[k];
  }
}

std::optional<std::size_t> PwaAbstraction::findRegion(const double* q) const {
  for (std::size_t i = 0; i < regions.size(); ++i)
    if (regions[i].box.contains(q)) return i;
  return std::nullopt;
}

bool PwaAbstraction::evaluate(const double* q, double& lower, double& upper) const {
  const auto r = findRegion(q);
  if (!r) return false;
  lower = regions[*r].planes.lower(q);
  upper = regions[*r].planes.upper(q);
  return true;
}

bool PwaAbstraction::evaluateRaw(const double* q_raw, double& lower, double& upper) const {
  std::vector<double> s(dim());
  scaling.toScaled(q_raw, s.data());
  return evaluate(s.data(), lower, upper);
}

PwaRegion PwaAbstraction::rawRegion(std::size_t i) const {
  PwaRegion r = regions[i];
  const int n = dim();
  for (int k = 0; k < n; ++k) {
    r.box.lo[k] = regions[i].box.lo[k] * scaling.scale[k] + scaling.offset[k];
    r.box.hi[k] = regions[i].box.hi[k] * scaling.scale[k] + scaling.offset[k];
  }
  boxToHalfspaces(r.box, r.S, r.beta);
  for (int k = 0; k < n; ++k) {
    r.planes.E_up[k] = regions[i].planes.E_up[k] / scaling.scale[k];
    r.planes.E_lo[k] = regions[i].planes.E_lo[k] / scaling.scale[k];
    r.planes.F_up -= r.planes.E_up[k] * scaling.offset[k];
    r.planes.F_lo -= r.planes.E_lo[k] * scaling.offset[k];
  }
  return r;
}

}  // namespace discern::abstraction
