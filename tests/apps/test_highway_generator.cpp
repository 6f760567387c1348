// The synthetic highway generator: written files read back by the highD reader; the physics
// (Euler-consistent positions and velocities within the noise bounds, speeds, lane changes of
// the planned sides and durations) checked on the read-back tracks; seeded reproducibility.
#include <string>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/read_file.hpp"
#include "apps/intent/highd_reader.hpp"
#include "apps/intent/highway_generator.hpp"
#include "apps/intent/intent_windows.hpp"
#include "core/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace discern::apps::intent;
namespace fs = std::filesystem;

namespace {

using discern::test::slurp;

HighwayOptions small() {
  HighwayOptions o;
  o.vehicles = 24;
  o.seed = 7;
  return o;
}

}  // namespace

TEST_CASE("generator: the three files read back, one track per vehicle", "[highway]") {
  const HighwayOptions o = small();
  const discern::test::TempDir dir("highway_roundtrip");
  CHECK(writeHighway(dir, o) == 3);
  const HighdData d = readHighd({dir});
  REQUIRE(d.tracks.size() == static_cast<std::size_t>(o.vehicles));
  CHECK(d.recordings[0].frame_rate == o.frame_rate);
  CHECK(d.recordings[0].upper_lane_markings.size() == static_cast<std::size_t>(o.lanes + 1));
  // Compare with the in-memory recording: every value is written as the shortest decimal that
  // reads back to the same double, so the read-back centre is the generated one exactly (the
  // recorded noise is the drawn noise, within V, with no rounding on top).
  const HighdRecording rec = generateHighway(o, 1);
  const VehicleTrack& t0 = d.tracks.front();
  const double s = rec.tracks_meta.front().driving_direction == 2 ? 1.0 : -1.0;
  std::size_t k = 0;
  for (const HighdTrackRow& r : rec.rows) {
    if (r.id != t0.id) continue;
    REQUIRE(k < t0.size());
    CHECK(t0.px[k] == s * (r.x + 0.5 * r.width));
    CHECK(t0.py[k] == -s * (r.y + 0.5 * r.height));
    CHECK(t0.vx[k] == s * r.x_velocity);
    CHECK(t0.vy[k] == -s * r.y_velocity);
    ++k;
  }
  CHECK(k == t0.size());
}

TEST_CASE("generator: positions follow the velocities (Euler at the frame rate) within the noise", "[highway]") {
  const HighwayOptions o = small();
  const discern::test::TempDir dir("highway_physics");
  writeHighway(dir, o);
  const HighdData d = readHighd({dir});
  const double dt = 1.0 / o.frame_rate;
  // |p_{k+1} - p_k - v_k dt| <= 2 pos_noise + vel_noise dt (the files round nothing; 1e-9 for
  // the floating-point sums of the corner and half the box).
  const double bound = 2 * o.pos_noise + o.vel_noise * dt + 1e-9;
  double worst = 0.0, v_lo = 1e9, v_hi = 0.0;
  for (const VehicleTrack& t : d.tracks)
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
      worst = std::max(worst, std::fabs(t.px[k + 1] - t.px[k] - t.vx[k] * dt));
      worst = std::max(worst, std::fabs(t.py[k + 1] - t.py[k] - t.vy[k] * dt));
      v_lo = std::min(v_lo, t.vx[k]);
      v_hi = std::max(v_hi, t.vx[k]);
    }
  CHECK(worst <= bound);
  // Speeds stay realistic: the drift toward v_pref is slow and the accelerations small.
  CHECK(v_lo > 20.0);
  CHECK(v_hi < 40.0);
}

TEST_CASE("generator: lane changes to both sides, lane keeping, realistic durations", "[highway]") {
  HighwayOptions o = small();
  o.vehicles = 30;
  const discern::test::TempDir dir("highway_lanes");
  writeHighway(dir, o);
  const HighdData d = readHighd({dir});
  WindowOptions w;
  const std::vector<IntentWindow> win = extractWindows(d.tracks, w);
  int count[3] = {0, 0, 0};
  for (const IntentWindow& x : win) ++count[static_cast<int>(x.intent)];
  // Vehicle i follows plan i % 3 (left, right, keep); every plan's window fits the road.
  CHECK(count[0] == 10);
  CHECK(count[1] == 10);
  CHECK(count[2] == 10);
  for (const IntentWindow& x : win) {
    const double py_end = x.x.back()[2];
    if (x.intent == Intent::Left) CHECK(py_end > 0.5 * o.lane_width);
    if (x.intent == Intent::Right) CHECK(py_end < -0.5 * o.lane_width);
    if (x.intent == Intent::Keep) CHECK(std::fabs(py_end) < 2 * o.drift_max + 2 * o.pos_noise + 0.1);
  }
  // Duration of each lane change: the time |v_y| exceeds a small threshold is at most D_max.
  for (const IntentWindow& x : win) {
    if (x.intent == Intent::Keep) continue;
    int moving = 0;
    for (const State& s : x.x) moving += std::fabs(s[3]) > 0.1 ? 1 : 0;
    CHECK(moving * x.dt <= o.duration_max + x.dt);
    CHECK(moving * x.dt >= 0.5 * o.duration_min);
  }
}

TEST_CASE("generator: seeded and reproducible", "[highway]") {
  HighwayOptions o = small();
  const discern::test::TempDir a("highway_seed_a"), b("highway_seed_b"), c("highway_seed_c");
  writeHighway(a, o);
  writeHighway(b, o);
  o.seed = 8;
  writeHighway(c, o);
  CHECK(slurp(a.path() + "/01_tracks.csv") == slurp(b.path() + "/01_tracks.csv"));
  CHECK(slurp(a.path() + "/01_tracksMeta.csv") == slurp(b.path() + "/01_tracksMeta.csv"));
  CHECK(slurp(a.path() + "/01_tracks.csv") != slurp(c.path() + "/01_tracks.csv"));
}

TEST_CASE("generator: the size estimate bounds the rows generated, within a factor", "[highway]") {
  // estimateHighwaySize takes each vehicle's pass at 0.9 v_min; the rows generated must not
  // exceed it (else the refusal of `generate-highway --max-memory` would let too large a data
  // set through). With every vehicle at the slowest speed (v_max = v_min) the bound is nearly
  // reached: the estimate stays within 2x of the rows (else it would refuse too much).
  for (double v_min : {24.0, 10.0}) {
    for (double road : {420.0, 150.0}) {
      HighwayOptions o = small();
      o.v_min = v_min;
      o.v_max = v_min;
      o.road_length = road;
      const HighdRecording rec = generateHighway(o, 1);
      const HighwaySize size = estimateHighwaySize(o);
      INFO("v_min " << v_min << ", road " << road << ": " << rec.rows.size() << " rows, estimate "
                    << size.rows_per_recording);
      CHECK(static_cast<double>(rec.rows.size()) <= size.rows_per_recording);
      CHECK(size.rows_per_recording <= 2.0 * static_cast<double>(rec.rows.size()));
      o.v_max = 36.0;  // speeds spread over [v_min, 36]: the bound still holds
      CHECK(static_cast<double>(generateHighway(o, 1).rows.size()) <= estimateHighwaySize(o).rows_per_recording);
    }
  }
}

TEST_CASE("generator: inconsistent options are refused with the option named", "[highway]") {
  auto message = [](HighwayOptions o) {
    try {
      checkHighwayOptions(o);
    } catch (const discern::core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  HighwayOptions o = small();
  CHECK(message(o) == "accepted");
  o.vehicles = 0;
  CHECK_THAT(message(o), Catch::Contains("--vehicles") && Catch::Contains(">= 1"));
  o = small();
  o.recordings = -1;
  CHECK_THAT(message(o), Catch::Contains("--recordings"));
  o = small();
  o.pos_noise = -1;
  CHECK_THAT(message(o), Catch::Contains("--pos-noise") && Catch::Contains(">= 0"));
  o = small();
  o.v_min = 40;
  CHECK_THAT(message(o), Catch::Contains("--v-min") && Catch::Contains("--v-max"));
  o = small();
  o.frame_rate = std::nan("");
  CHECK_THAT(message(o), Catch::Contains("--frame-rate"));
  o = small();
  o.vehicles = 0;
  CHECK_THROWS_AS(writeHighway("never_written", o), discern::core::InputError);
  CHECK(!fs::exists("never_written"));
}
