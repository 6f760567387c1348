// The highD reader on hand-made fixtures (tests/apps/data/highd_*): the conversion to the
// driver's frame checked against values computed by hand from the rows, and every malformed
// file rejected with its file, line and column.
#include <catch2/catch.hpp>

#include <string>

#include "apps/intent/highd_reader.hpp"
#include "core/error.hpp"

using namespace discern::apps::intent;

namespace {
std::string data(const std::string& rel) { return std::string(DISCERN_TEST_DIR) + "/apps/data/" + rel; }

/// Runs the reader, expects an InputError and returns it.
discern::core::InputError readError(const std::string& folder) {
  try {
    readHighd({data(folder)});
  } catch (const discern::core::InputError& e) {
    return e;
  }
  FAIL("no InputError for " << folder);
  return discern::core::InputError("unreachable");
}
}  // namespace

TEST_CASE("highD: centre, driver's frame and lane direction for both driving directions", "[highd]") {
  const HighdData d = readHighd({data("highd_small")});
  REQUIRE(d.recordings.size() == 1);
  CHECK(d.recordings[0].frame_rate == 25.0);
  CHECK(d.recordings[0].upper_lane_markings == std::vector<double>{8.0, 11.75, 15.5});
  REQUIRE(d.tracks.size() == 2);
  CHECK(d.num_lane_changes == std::vector<int>{1, 0});

  // Vehicle 1, drivingDirection 1 (toward -x): corner (100, 10), box 4 x 2 -> centre (102, 11);
  // forward is -x, the driver's left is +y.
  const VehicleTrack& a = d.tracks[0];
  CHECK(a.id == 1);
  CHECK(a.length == 4.0);
  CHECK(a.width == 2.0);
  CHECK(a.left_lane_step == 1);
  REQUIRE(a.size() == 3);
  CHECK(a.frame == std::vector<int>{1, 2, 3});
  CHECK(a.px[0] == Approx(-102.0));
  CHECK(a.py[0] == Approx(11.0));
  CHECK(a.px[2] == Approx(-99.6));
  CHECK(a.py[2] == Approx(11.9));
  CHECK(a.vx[0] == Approx(30.0));  // xVelocity -30 toward -x is +30 forward
  CHECK(a.vy[0] == Approx(0.5));
  CHECK(a.ax[0] == Approx(-0.1));
  CHECK(a.ay[0] == Approx(0.2));
  CHECK(a.lane == std::vector<int>{2, 2, 3});  // 2 -> 3 is a left change in direction 1

  // Vehicle 2, drivingDirection 2 (toward +x): corner (50, 20), box 5 x 1.8 -> centre (52.5, 20.9);
  // the driver's left is -y.
  const VehicleTrack& b = d.tracks[1];
  CHECK(b.left_lane_step == -1);
  CHECK(b.frame.front() == 2);
  CHECK(b.px[0] == Approx(52.5));
  CHECK(b.py[0] == Approx(-20.9));
  CHECK(b.px[2] == Approx(54.5));
  CHECK(b.vx[0] == Approx(25.0));
  CHECK(b.vy[0] == Approx(0.4));
  CHECK(b.ax[0] == Approx(-0.3));
  CHECK(b.ay[0] == Approx(-0.05));
  CHECK(b.key() == "1:2");
}

TEST_CASE("highD: a folder, one of the three files, or several paths name the same recording", "[highd]") {
  const auto by_folder = findHighdRecordings({data("highd_small")});
  const auto by_file = findHighdRecordings({data("highd_small/01_tracksMeta.csv")});
  const auto both = findHighdRecordings({data("highd_small"), data("highd_small/01_tracks.csv")});
  REQUIRE(by_folder.size() == 1);
  CHECK(by_file.size() == 1);
  CHECK(both.size() == 1);  // read once
  CHECK(readHighd({data("highd_small/01_tracks.csv")}).tracks.size() == 2);
  CHECK_THROWS_AS(readHighd({data("no_such_folder")}), discern::core::InputError);
  CHECK_THROWS_AS(readHighd({data("ngsim/trajectories.csv")}), discern::core::InputError);
}

TEST_CASE("highD: malformed files name the file, the line and the column", "[highd]") {
  struct Case {
    const char* folder;
    const char* file;
    long line;
    const char* column;
  };
  for (const Case& c : {Case{"highd_bad", "01_tracks.csv", 3, "x"},
                        Case{"highd_missing_column", "01_tracks.csv", 1, "laneId"},
                        Case{"highd_frame_gap", "01_tracks.csv", 4, "frame"},
                        Case{"highd_unknown_id", "01_tracks.csv", 6, "id"},
                        Case{"highd_bad_direction", "01_tracksMeta.csv", 3, "drivingDirection"}}) {
    INFO(c.folder);
    const discern::core::InputError e = readError(c.folder);
    CHECK(e.file().find(c.file) != std::string::npos);
    CHECK(e.line() == c.line);
    CHECK(e.field() == c.column);
  }
}
