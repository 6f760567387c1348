#pragma once
/// \file gnuplot.hpp
/// The shared gnuplot runner of the figure writers: a figure is a set of data files and a
/// script that plots them; `renderFigure` writes both into a folder and runs `gnuplot` once per
/// terminal (PNG, SVG). The data files stay beside the pictures, so every plotted number can be
/// checked (tests read them back) and the figure redrawn by hand (`gnuplot STEM.gp`).
///
/// \code
///   GnuplotFigure fig;
///   fig.stem = "fig1";
///   fig.data.push_back({"fig1_points.dat", "# p_x p_y\n0 0\n1 0.5\n"});
///   fig.plot = "plot 'fig1_points.dat' using 1:2 with points title 'data'";
///   renderFigure(fig, "report");   // report/fig1.png, report/fig1.svg, report/fig1.gp
/// \endcode
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace discern::apps {

/// gnuplot is not installed (or not on PATH): the message says so and how to get it.
class GnuplotMissing : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GnuplotFigure {
  std::string stem;  ///< file name without extension: STEM.png, STEM.svg, STEM.gp
  std::vector<std::pair<std::string, std::string>> data;  ///< (file name, content)
  std::string plot;  ///< gnuplot commands after the terminal and output lines
  int width = 1000, height = 650;
};

/// True if a `gnuplot` program runs.
bool gnuplotAvailable();

/// Writes the data files and STEM.gp into `dir` (created), then runs gnuplot for STEM.png and
/// STEM.svg (each written to a temporary name, renamed when gnuplot succeeded). Throws
/// GnuplotMissing if gnuplot is not available (after writing the data and the script), std::runtime_error if it fails (with its stderr).
/// Returns the paths of the two pictures.
std::vector<std::string> renderFigure(const GnuplotFigure& figure, const std::string& dir);

/// Quotes a string for a gnuplot script ('...' with ' doubled).
std::string gnuplotQuote(const std::string& text);

}  // namespace discern::apps
