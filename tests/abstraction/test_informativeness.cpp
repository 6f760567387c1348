// The informativeness report (informativeness.hpp) against a hand-made abstraction: bands,
// the data-driven band by brute force, the points outside, the share of the data box covered.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "abstraction/informativeness.hpp"

using namespace discern;
using namespace discern::abstraction;

namespace {

/// f_lo_pwa = 0, f_up_pwa = 1 + q on the region [0, 0.5] (of the 1-D box [0, 1]).
PwaAbstraction halfDomain() {
  PwaAbstraction p;
  p.scaling = InputScaling::identity(1);
  p.bound.lo = {0.0};
  p.bound.hi = {1.0};
  PwaRegion r;
  r.box.lo = {0.0};
  r.box.hi = {0.5};
  boxToHalfspaces(r.box, r.S, r.beta);
  r.planes.E_lo = {0.0};
  r.planes.F_lo = 0.0;
  r.planes.E_up = {1.0};
  r.planes.F_up = 1.0;
  r.shift_up = 0.25;
  r.shift_lo = 0.5;
  r.sigma = 0.75;
  r.lipschitz = 2.0;
  p.regions.push_back(r);
  return p;
}

}  // namespace

TEST_CASE("informativeness: bands, f_D band, outside points and coverage", "[abstraction][informativeness]") {
  SampleSet s(1);
  s.add({0.0}, 0.2);
  s.add({1.0}, 0.6);
  const DataDrivenBounds b(s, Norm::Inf, 2.0);
  const PwaAbstraction p = halfDomain();
  const double pts[4] = {0.0, 0.25, 0.5, 1.0};  // 1.0 is outside the domain
  const BandComparison c = compareBands(p, b, pts, 4);
  CHECK(c.inside == 3);
  CHECK(c.outside == 1);
  CHECK(c.band.mean == Approx((1.0 + 1.25 + 1.5) / 3));
  CHECK(c.band.max == Approx(1.5));
  double fd = 0.0, fd_max = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double band = b.upperBruteForce(&pts[i]) - b.lowerBruteForce(&pts[i]);
    fd += band / 3;
    fd_max = std::max(fd_max, band);
  }
  CHECK(c.fd_band.mean == Approx(fd));
  CHECK(c.fd_band.max == Approx(fd_max));
  CHECK(c.ratio == Approx(c.band.mean / fd));

  const Informativeness info = assessInformativeness(p, b, pts, 4);
  CHECK(info.regions == 1);
  CHECK(info.largest_shift == 0.5);
  CHECK(info.largest_sigma == 0.75);
  CHECK(info.lipschitz_min == 2.0);
  CHECK(info.lipschitz_max == 2.0);
  // Uniform points of [0, 1] (the points' box): about half lie in [0, 0.5].
  CHECK(info.coverage == Approx(0.5).margin(0.04));
  CHECK(info.in_box.inside + info.in_box.outside == InformativenessOptions{}.box_points);
}

TEST_CASE("informativeness: a zero f_D band gives an infinite ratio", "[abstraction][informativeness]") {
  SampleSet s(1);
  s.add({0.25}, 1.0);
  const DataDrivenBounds b(s, Norm::Inf, 0.0);  // f_D = 1 exactly everywhere
  const double q = 0.25;
  const BandComparison c = compareBands(halfDomain(), b, &q, 1);
  CHECK(c.fd_band.mean == 0.0);
  CHECK(c.ratio == std::numeric_limits<double>::infinity());
}
