#pragma once
/// \file abstraction_plot.hpp
/// A 1-D slice through an abstraction, the data of a Fig. 1-style picture: along input `axis`
/// (raw units), the other inputs fixed at chosen raw values, the data-driven bounds f_lo_D,
/// f_up_D (Prop. 1) and the piecewise-affine band f_lo_pwa, f_up_pwa (NaN outside the domain),
/// plus the data points projected onto the axis. Used by `discern abstract --plot` and by the
/// intent report's Fig. 1.
#include <string>
#include <vector>

#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/pwa_abstraction.hpp"
#include "abstraction/sample_set.hpp"
#include "apps/gnuplot.hpp"

namespace discern::apps {

struct SliceCurve {
  int axis = 0;
  std::vector<double> fixed;  ///< raw input point of the slice (fixed[axis] unused)
  std::vector<double> x;      ///< raw values along the axis
  std::vector<double> lo_d, up_d, lo_pwa, up_pwa;
};

/// Median of each input of a (raw) sample set.
std::vector<double> medianInputs(const abstraction::SampleSet& raw);

/// Evaluates the slice at `points` equally spaced raw values in [lo, hi]. `bounds` is in the
/// abstraction's scaled inputs (as built by the abstraction stage / `discern abstract`).
SliceCurve evaluateSlice(const abstraction::PwaAbstraction& pwa, const abstraction::DataDrivenBounds& bounds,
                         int axis, const std::vector<double>& fixed, double lo, double hi, int points);

/// "x lo_d up_d lo_pwa up_pwa" rows (nan where outside the domain), with a comment header.
std::string sliceDataText(const SliceCurve& c, const std::string& axis_name);
/// "x p" rows of the data points, projected on the axis.
std::string pointsDataText(const abstraction::SampleSet& raw, int axis);

/// The Fig. 1-style figure: data points, f_up_D / f_lo_D, the shaded piecewise-affine band.
GnuplotFigure sliceFigure(const std::string& stem, const std::string& title, const std::string& axis_name,
                          const std::string& output_name, const SliceCurve& curve,
                          const abstraction::SampleSet& raw);

}  // namespace discern::apps
