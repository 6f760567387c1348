#include "apps/abstraction_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace discern::apps {

std::vector<double> medianInputs(const abstraction::SampleSet& raw) {
  std::vector<double> med(static_cast<std::size_t>(raw.dim()), 0.0);
  if (raw.empty()) return med;
  std::vector<double> col(raw.size());
  for (int k = 0; k < raw.dim(); ++k) {
    for (std::size_t j = 0; j < raw.size(); ++j) col[j] = raw.q(j)[k];
    std::nth_element(col.begin(), col.begin() + static_cast<long>(col.size() / 2), col.end());
    med[k] = col[col.size() / 2];
  }
  return med;
}

SliceCurve evaluateSlice(const abstraction::PwaAbstraction& pwa, const abstraction::DataDrivenBounds& bounds,
                         int axis, const std::vector<double>& fixed, double lo, double hi, int points) {
  SliceCurve c;
  c.axis = axis;
  c.fixed = fixed;
  const int n = pwa.dim();
  std::vector<double> raw(fixed), scaled(static_cast<std::size_t>(n));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < points; ++i) {
    raw[axis] = points > 1 ? lo + (hi - lo) * i / (points - 1) : lo;
    pwa.scaling.toScaled(raw.data(), scaled.data());
    double l = 0, u = 0;
    const bool inside = pwa.evaluate(scaled.data(), l, u);
    c.x.push_back(raw[axis]);
    c.lo_d.push_back(bounds.lower(scaled.data()));
    c.up_d.push_back(bounds.upper(scaled.data()));
    c.lo_pwa.push_back(inside ? l : nan);
    c.up_pwa.push_back(inside ? u : nan);
  }
  return c;
}

std::string sliceDataText(const SliceCurve& c, const std::string& axis_name) {
  std::string s = "# slice along " + axis_name + ", other inputs fixed at:";
  for (std::size_t k = 0; k < c.fixed.size(); ++k)
    if (static_cast<int>(k) != c.axis) s += fmt::format(" [{}]={:.17g}", k, c.fixed[k]);
  s += "\n# " + axis_name + " f_lo_d f_up_d f_lo_pwa f_up_pwa\n";
  for (std::size_t i = 0; i < c.x.size(); ++i)
    s += fmt::format("{:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", c.x[i], c.lo_d[i], c.up_d[i], c.lo_pwa[i],
                     c.up_pwa[i]);
  return s;
}

std::string pointsDataText(const abstraction::SampleSet& raw, int axis) {
  std::string s = "# input[" + std::to_string(axis) + "] output\n";
  for (std::size_t j = 0; j < raw.size(); ++j) s += fmt::format("{:.17g} {:.17g}\n", raw.q(j)[axis], raw.p(j));
  return s;
}

GnuplotFigure sliceFigure(const std::string& stem, const std::string& title, const std::string& axis_name,
                          const std::string& output_name, const SliceCurve& curve,
                          const abstraction::SampleSet& raw) {
  GnuplotFigure f;
  f.stem = stem;
  const std::string curve_file = stem + "_slice.dat", points_file = stem + "_points.dat";
  f.data.push_back({curve_file, sliceDataText(curve, axis_name)});
  f.data.push_back({points_file, pointsDataText(raw, curve.axis)});
  f.plot = "set title " + gnuplotQuote(title) + " noenhanced\n" + "set xlabel " + gnuplotQuote(axis_name) +
           " noenhanced\nset ylabel " + gnuplotQuote(output_name) +
           " noenhanced\nset key outside right top\nset grid\nset datafile missing 'nan'\n" +
           "plot " + gnuplotQuote(curve_file) +
           " using 1:4:5 with filledcurves fc rgb '#9ecae1' fs transparent solid 0.5 title 'piecewise-affine band', \\\n"
           "     " + gnuplotQuote(points_file) + " using 1:2 with points pt 7 ps 0.3 lc rgb '#636363' title 'data (projected)', \\\n"
           "     " + gnuplotQuote(curve_file) + " using 1:3 with lines lw 1.5 lc rgb '#d62728' title 'f_up_D', \\\n"
           "     " + gnuplotQuote(curve_file) + " using 1:2 with lines lw 1.5 lc rgb '#2ca02c' title 'f_lo_D'";
  return f;
}

}  // namespace discern::apps
