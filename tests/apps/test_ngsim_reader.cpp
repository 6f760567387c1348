// The NGSIM reader on a hand-made fixture (tests/apps/data/ngsim): feet to metres, the front
// centre to the centre, Local_X to the driver's left, rows sorted by frame, velocities by
// central differences; a gap in the frames is rejected with file, line and column.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "apps/intent/intent_windows.hpp"
#include "apps/intent/ngsim_reader.hpp"
#include "core/error.hpp"

using namespace discern::apps::intent;

namespace {
std::string data(const std::string& rel) { return std::string(DISCERN_TEST_DIR) + "/apps/data/" + rel; }
}  // namespace

TEST_CASE("NGSIM: units, centre, lateral sign and frame order", "[ngsim]") {
  const std::vector<VehicleTrack> t = readNgsim(data("ngsim/trajectories.csv"));
  REQUIRE(t.size() == 2);
  const VehicleTrack& a = t[0];  // vehicle 7, rows out of order in the file
  CHECK(a.id == 7);
  CHECK(a.frame_rate == 10.0);
  CHECK(a.frame == std::vector<int>{101, 102, 103});
  CHECK(a.left_lane_step == -1);
  CHECK(a.length == Approx(16.0 * 0.3048));
  // Local_Y 100 ft at the front, length 16 ft -> centre 92 ft; Local_X 30 ft -> p_y = -30 ft.
  CHECK(a.px[0] == Approx(92.0 * 0.3048));
  CHECK(a.py[0] == Approx(-30.0 * 0.3048));
  CHECK(a.px[2] == Approx(100.0 * 0.3048));
  // Central difference at frame 102: (108 - 100) ft / 0.2 s = 40 ft/s; lateral (-24 + 30) / 0.2 = 30 ft/s.
  CHECK(a.vx[1] == Approx(40.0 * 0.3048));
  CHECK(a.vy[1] == Approx(30.0 * 0.3048));
  CHECK(a.vx[0] == Approx(40.0 * 0.3048));  // one-sided: (104 - 100) / 0.1
  CHECK(a.ax[0] == Approx(1.0 * 0.3048));
  CHECK(std::isnan(a.ay[0]));
  CHECK(a.lane == std::vector<int>{3, 3, 2});
}

TEST_CASE("NGSIM: a decreasing Lane_ID is a left lane change", "[ngsim]") {
  std::vector<VehicleTrack> t = readNgsim(data("ngsim/trajectories.csv"));
  WindowOptions o;
  o.before = 0.1;  // one frame before the crossing
  o.length = 0.1;
  o.dt = 0.1;
  const std::vector<IntentWindow> w = extractWindows(t, o);
  REQUIRE(!w.empty());
  CHECK(w[0].intent == Intent::Left);
  CHECK(w[0].first_frame == 102);
}

TEST_CASE("NGSIM: a gap in a vehicle's frames names file, line and column", "[ngsim]") {
  try {
    readNgsim(data("ngsim/frame_gap.csv"));
    FAIL("no error");
  } catch (const discern::core::InputError& e) {
    CHECK(e.line() == 3);
    CHECK(e.field() == "Frame_ID");
    CHECK(e.file().find("frame_gap.csv") != std::string::npos);
  }
}
