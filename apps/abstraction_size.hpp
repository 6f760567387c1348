#pragma once
/// \file abstraction_size.hpp
/// The size of an abstraction before it is built, so that a resolution that cannot fit is
/// refused up front instead of after gigabytes. Alg. 2 evaluates f_D at every point of a grid
/// over each region (abstraction/grid.hpp: ceil(width_k / r) intervals along input k), and the
/// regions are the cells of Alg. 3 (pieces p_k along k) shrunk to their data. A region is at
/// most a cell, of width W_k / p_k along k for a partitioned box of scaled width W_k, so all
/// regions together hold at most
///     G = prod_k p_k (ceil(W_k / (p_k r)) + 1)
/// grid points (with every cell kept and unshrunk). Each takes (n + 2) doubles for its
/// coordinates and the two bounds, and a row of the Lemma 1 LP when it enters one.
///
/// \code
///   const double g = gridPointsBound({1.0, 1.0}, {4, 4}, 1e-4);   // 1.6e9
///   checkGridPoints(g, options.max_grid_points, "--resolution 0.0001");
/// \endcode
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"

namespace discern::apps {

/// The default cap on G (--max-grid-points): about 0.4 GB of grid data in 3 inputs.
inline constexpr std::int64_t kDefaultMaxGridPoints = 10'000'000;

/// G above for scaled widths W_k, pieces p_k (empty: 1 each) and resolution r > 0; a double,
/// since G may exceed every integer type.
inline double gridPointsBound(const std::vector<double>& widths, const std::vector<int>& pieces, double r) {
  double g = 1.0;
  for (std::size_t k = 0; k < widths.size(); ++k) {
    const double p = pieces.empty() ? 1.0 : static_cast<double>(pieces[k]);
    g *= p * (std::max(1.0, std::ceil(widths[k] / (p * r) - 1e-9)) + 1.0);
  }
  return g;
}

/// Throws core::InputError naming `what` (the options that set the size) when G > cap.
inline void checkGridPoints(double g, std::int64_t cap, const std::string& what, int inputs) {
  if (g <= static_cast<double>(cap)) return;
  const double bytes = g * 8.0 * (inputs + 2);
  throw core::InputError({}, 0, "--resolution",
                         fmt::format("{} needs up to {:.3g} grid points (Alg. 2, about {:.3g} GB for "
                                     "them alone), above the cap of {} (raise it with "
                                     "--max-grid-points, or choose a coarser --resolution)",
                                     what, g, bytes / 1e9, cap));
}

}  // namespace discern::apps
