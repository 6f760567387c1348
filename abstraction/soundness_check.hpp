#pragma once
/// \file soundness_check.hpp
/// Checks the sandwich (15) of a piecewise-affine abstraction against its data-driven bounds:
///     f_lo_pwa <= f_lo_D <= f_up_D <= f_up_pwa
/// at dense samples of every region (the region's box corners, every grid point and cell centre
/// of its resolution-r grid, and random points), and that every sample j inside the domain is
/// consistent with the band given its noise:
///     f_up_pwa(q_j) >= p_j - eps_p,j - L eps_q,j   and   f_lo_pwa(q_j) <= p_j + eps_p,j + L eps_q,j
/// (f(q_j) lies within eps_p,j + L eps_q,j of p_j when f is L-Lipschitz). A region with its own
/// Lipschitz constant (local_lipschitz.hpp) is checked against the bounds it was built for: the
/// samples of its recorded box with its L. Reports the largest violation; the abstraction is
/// sound when it is <= the tolerance (1e-9).
#include <cstdint>
#include <string>

#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/pwa_abstraction.hpp"

namespace discern::abstraction {

struct SoundnessOptions {
  int random_per_region = 200;
  std::uint64_t seed = 1;
  double tolerance = 1e-9;
  std::size_t max_grid_points_per_region = 20000;  ///< beyond this, grid points are subsampled
};

struct SoundnessReport {
  double max_violation = 0.0;       ///< over all checks (<= 0 when every inequality holds)
  double lower_violation = 0.0;     ///< max f_lo_pwa - f_lo_D
  double order_violation = 0.0;     ///< max f_lo_D - f_up_D
  double upper_violation = 0.0;     ///< max f_up_D - f_up_pwa
  double data_violation = 0.0;      ///< largest data point outside the band with its noise
  std::size_t points_checked = 0;
  std::size_t data_checked = 0;
  bool ok = false;                  ///< max_violation <= tolerance
  std::string worst;                ///< where the largest violation occurred
};

SoundnessReport checkSoundness(const PwaAbstraction& pwa, const DataDrivenBounds& bounds,
                               const SoundnessOptions& options = {});

}  // namespace discern::abstraction
