// The data written for gnuplot by `discern abstract --plot` and Fig. 1 (abstraction_plot.hpp):
// every row of the slice file holds the values PwaAbstraction::evaluate and the brute-force
// Prop. 1 bounds give at that point (scaled by hand), the sandwich holds on it, and the files
// parse back to the same numbers; with gnuplot installed, the pictures are real PNG/SVG files.
#include <string>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "abstraction/data_driven_bounds.hpp"
#include "abstraction/input_scaling.hpp"
#include "abstraction/lipschitz_estimate.hpp"
#include "abstraction/partition.hpp"
#include "apps/abstraction_plot.hpp"
#include "apps/gnuplot.hpp"
#include "tests/support/temp_dir.hpp"

using namespace discern::abstraction;
using namespace discern::apps;
namespace fs = std::filesystem;

namespace {

struct Fixture {
  SampleSet raw{2};
  InputScaling scaling;
  std::unique_ptr<DataDrivenBounds> bounds;
  PwaAbstraction pwa;
  Fixture() {
    // f(a, b) = sin(a) + 0.5 b on a 15 x 15 grid, a in [0, 3], b in [10, 20], noise bound 0.01.
    for (int i = 0; i < 15; ++i)
      for (int j = 0; j < 15; ++j) {
        const double a = 3.0 * i / 14, b = 10 + 10.0 * j / 14;
        raw.add({a, b}, std::sin(a) + 0.5 * b + 0.01 * std::cos(7 * i + j), 0.0, 0.01);
      }
    scaling = InputScaling::fromData(raw, ScalingMode::DataRange);
    const SampleSet scaled = scaling.apply(raw);
    const double L = estimateLipschitz(scaled).upper_bound;
    bounds = std::make_unique<DataDrivenBounds>(scaled, Norm::Inf, L);
    PartitionOptions po;
    po.pieces = {3, 1};
    pwa = abstractPartition(*bounds, dataBox(scaled), po, scaling);
  }
};

std::vector<std::vector<double>> parseRows(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<double> r;
    std::string tok;
    while (ls >> tok) r.push_back(tok == "nan" ? NAN : std::stod(tok));
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("slice: every plotted value is the abstraction's and the bounds' value there", "[slice]") {
  const Fixture fx;
  const std::vector<double> med = medianInputs(fx.raw);
  CHECK(med[0] == Approx(3.0 * 7 / 14));
  CHECK(med[1] == Approx(15.0));
  const std::vector<double> fixed = {0.0, 12.5};
  const SliceCurve c = evaluateSlice(fx.pwa, *fx.bounds, 0, fixed, -0.2, 3.2, 101);
  const std::vector<std::vector<double>> rows = parseRows(sliceDataText(c, "a"));
  REQUIRE(rows.size() == 101);
  int inside = 0;
  for (const auto& r : rows) {
    REQUIRE(r.size() == 5);
    const double q[2] = {(r[0] - fx.scaling.offset[0]) / fx.scaling.scale[0],
                         (12.5 - fx.scaling.offset[1]) / fx.scaling.scale[1]};
    CHECK(r[1] == fx.bounds->lowerBruteForce(q));
    CHECK(r[2] == fx.bounds->upperBruteForce(q));
    double lo = 0, up = 0;
    if (fx.pwa.evaluate(q, lo, up)) {
      ++inside;
      CHECK(r[3] == lo);
      CHECK(r[4] == up);
      CHECK(r[3] <= r[1] + 1e-9);
      CHECK(r[2] <= r[4] + 1e-9);
    } else {
      CHECK(std::isnan(r[3]));
      CHECK(std::isnan(r[4]));
    }
  }
  CHECK(inside > 80);   // [0, 3] lies in the domain,
  CHECK(inside < 101);  // the ends -0.2 and 3.2 do not
  // The data points file: the raw samples projected on the axis.
  const auto pts = parseRows(pointsDataText(fx.raw, 1));
  REQUIRE(pts.size() == fx.raw.size());
  CHECK(pts[17][0] == fx.raw.q(17)[1]);
  CHECK(pts[17][1] == fx.raw.p(17));
}

TEST_CASE("slice figure: data files on disk match, pictures drawn when gnuplot is there", "[slice]") {
  const Fixture fx;
  const SliceCurve c = evaluateSlice(fx.pwa, *fx.bounds, 1, medianInputs(fx.raw), 10, 20, 50);
  const GnuplotFigure f = sliceFigure("slice_b", "f along b", "b", "f", c, fx.raw);
  const discern::test::TempDir dir_holder("slice");
  const std::string& dir = dir_holder.path();
  std::vector<std::string> pictures;
  try {
    pictures = renderFigure(f, dir);
  } catch (const GnuplotMissing&) {
    WARN("gnuplot missing: only the data files are checked");
  }
  std::ifstream in(dir + "/slice_b_slice.dat");
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK(ss.str() == sliceDataText(c, "b"));
  CHECK(fs::exists(dir + "/slice_b.gp"));
  if (gnuplotAvailable()) {
    REQUIRE(pictures.size() == 2);
    std::ifstream png(dir + "/slice_b.png", std::ios::binary);
    char magic[4] = {};
    png.read(magic, 4);
    CHECK(std::string(magic + 1, 3) == "PNG");
    std::ifstream svg(dir + "/slice_b.svg");
    std::stringstream s2;
    s2 << svg.rdbuf();
    CHECK(s2.str().find("<svg") != std::string::npos);
  }
}
