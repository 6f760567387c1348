// Algorithm 3's divBounds with pieces per dimension; regions that hug the data.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "abstraction/lipschitz_estimate.hpp"
#include "abstraction/partition.hpp"

using namespace discern::abstraction;

TEST_CASE("divideBox: pieces per dimension tile the box", "[abstraction][partition]") {
  Box b;
  b.lo = {0.0, -1.0, 2.0};
  b.hi = {1.0, 1.0, 3.0};
  const std::vector<Box> cells = divideBox(b, {2, 3, 1});
  REQUIRE(cells.size() == 6);
  double volume = 0.0;
  for (const Box& c : cells) {
    double v = 1.0;
    for (int k = 0; k < 3; ++k) {
      CHECK(c.lo[k] >= b.lo[k]);
      CHECK(c.hi[k] <= b.hi[k]);
      v *= c.hi[k] - c.lo[k];
    }
    volume += v;
  }
  CHECK(volume == Approx(2.0));
  CHECK(cells[0].hi[0] == 0.5);
  CHECK(cells[1].lo[0] == 0.5);
  CHECK(cells[5].hi[1] == 1.0);  // last line is exactly hi
  CHECK_THROWS(divideBox(b, {2, 0, 1}));
  CHECK_THROWS(divideBox(b, {2, 2}));
}

TEST_CASE("Regions: sparse cells dropped, kept cells shrunk to data plus margin", "[abstraction][partition]") {
  // 2-D data: a dense blob near (0.2, 0.2), three points near (0.9, 0.9), none elsewhere.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampleSet s(2);
  for (int j = 0; j < 200; ++j) {
    const double x = 0.1 + 0.2 * u(rng), y = 0.1 + 0.2 * u(rng);
    s.add({x, y}, x + y);
  }
  s.add({0.85, 0.9}, 1.75);
  s.add({0.9, 0.95}, 1.85);
  s.add({1.0, 1.0}, 2.0);
  s.add({0.0, 0.0}, 0.0);
  const DataDrivenBounds b(s, Norm::Inf, estimateLipschitz(s).L);
  Box box;
  box.lo = {0.0, 0.0};
  box.hi = {1.0, 1.0};
  PartitionOptions opt;
  opt.pieces = {2, 2};
  opt.margin = 0.01;
  opt.abstraction.resolution = 0.1;
  const PwaAbstraction all = abstractPartition(b, box, opt, InputScaling::identity(2));
  REQUIRE(all.regions.size() == 2);  // two of four cells hold data
  for (const auto& r : all.regions) {
    if (r.cell == std::vector<int>{0, 0}) {
      CHECK(r.stats.data_points == 201);
      CHECK(r.box.lo[0] == 0.0);  // clipped to the cell
      CHECK(r.box.hi[0] <= 0.3 + 0.01);
    } else {
      CHECK(r.cell == std::vector<int>{1, 1});
      CHECK(r.stats.data_points == 3);
      CHECK(r.box.lo[0] == Approx(0.84));
      CHECK(r.box.hi[1] == 1.0);
    }
    CHECK(r.theta >= r.theta_lp);
    CHECK(r.theta == Approx(r.theta_lp + 2.0 * r.sigma));
    CHECK(r.stats.band_mean <= r.stats.band_max);
    CHECK(r.stats.band_max_relative == Approx(r.stats.band_max / 2.0));
  }
  opt.min_points = 10;
  CHECK(abstractPartition(b, box, opt, InputScaling::identity(2)).regions.size() == 1);
  opt.min_points = 0;
  opt.shrink_to_data = false;
  const PwaAbstraction every = abstractPartition(b, box, opt, InputScaling::identity(2));
  REQUIRE(every.regions.size() == 4);
  CHECK(every.regions[1].box.lo == std::vector<double>{0.5, 0.0});
  CHECK(every.regions[1].box.hi == std::vector<double>{1.0, 0.5});
  // Shrinking tightens the band where the data are.
  CHECK(all.regions[0].theta < every.regions[0].theta);
  // Recorded parameters.
  CHECK(all.pieces == std::vector<int>{2, 2});
  CHECK(all.lipschitz == b.lipschitz());
  CHECK(all.resolution == 0.1);
}
