#pragma once
/// \file informativeness.hpp
/// How much an abstraction says about f: its band f_up_pwa - f_lo_pwa against the data-driven
/// band f_up_D - f_lo_D of Prop. 1 that it must contain (15), at given points (the training
/// points) and at uniform points of their bounding box (the data box), with the share of that
/// box the domain (the union of the regions) covers. A band ratio near 1 means the models are
/// told apart by the dynamics learned from the data; a large one, by their domains.
///
/// \code
///   const Informativeness info = assessInformativeness(pwa, bounds, points, m, {});
///   std::printf("band %.3g vs f_D %.3g (x%.2g), domain covers %.1f %%\n", info.at_points.band.mean,
///               info.at_points.fd_band.mean, info.at_points.ratio, 100 * info.coverage);
/// \endcode
#include <cstddef>
#include <cstdint>

#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/pwa_abstraction.hpp"

namespace discern::abstraction {

struct InformativenessOptions {
  std::size_t box_points = 3000;  ///< uniform points of the data box
  std::uint64_t seed = 1;
};

struct BandStats {
  double mean = 0.0, max = 0.0;
};

/// Bands at a set of points inside the domain.
struct BandComparison {
  BandStats band;         ///< f_up_pwa - f_lo_pwa
  BandStats fd_band;      ///< f_up_D - f_lo_D
  double ratio = 0.0;     ///< band.mean / fd_band.mean (+inf when the latter is 0)
  std::size_t inside = 0; ///< points inside the domain (the statistics are over these)
  std::size_t outside = 0;
};

struct Informativeness {
  BandComparison at_points;   ///< at the given points
  BandComparison in_box;      ///< at uniform points of the given points' box
  double coverage = 0.0;      ///< in_box.inside / box_points
  std::size_t regions = 0;
  double largest_shift = 0.0; ///< the largest shift applied to a plane (either side)
  double largest_sigma = 0.0; ///< the largest sigma of Prop. 2 of a region
  double lipschitz_min = 0.0, lipschitz_max = 0.0;  ///< the regions' L (all the global one unless local)
};

/// `points`: m points in scaled inputs, row-major.
Informativeness assessInformativeness(const PwaAbstraction& pwa, const DataDrivenBounds& bounds, const double* points,
                                      std::size_t m, const InformativenessOptions& options = {});

/// The bands at the given points (scaled inputs) inside the domain.
BandComparison compareBands(const PwaAbstraction& pwa, const DataDrivenBounds& bounds, const double* points,
                            std::size_t m);

}  // namespace discern::abstraction
