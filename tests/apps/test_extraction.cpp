// Extraction, normalization, sample sets and the split, on hand-built tracks whose windows,
// origins and differences are known in closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "apps/intent/intent_samples.hpp"
#include "apps/intent/intent_windows.hpp"
#include "core/error.hpp"

using namespace discern::apps::intent;

namespace {

/// A track at 25 Hz of `frames` frames: p_x = 10 + 30 t, v_x = 30, p_y = 2 + 0.1 t^2, v_y = 0.2 t,
/// lane `lane0` until frame index `change` (then lane0 + step), no change if change < 0.
VehicleTrack track(int id, int frames, int change, int lane0, int step, int left_lane_step) {
  VehicleTrack t;
  t.id = id;
  t.recording = 1;
  t.frame_rate = 25.0;
  t.left_lane_step = left_lane_step;
  for (int k = 0; k < frames; ++k) {
    const double s = k / 25.0;
    t.frame.push_back(100 + k);
    t.px.push_back(10 + 30 * s);
    t.vx.push_back(30);
    t.py.push_back(2 + 0.1 * s * s);
    t.vy.push_back(0.2 * s);
    t.ax.push_back(0);
    t.ay.push_back(0.2);
    t.lane.push_back(change >= 0 && k >= change ? lane0 + step : lane0);
  }
  return t;
}

}  // namespace

TEST_CASE("windows: aligned on the crossing, normalized to the origin", "[extraction]") {
  WindowOptions o;  // 4 s before, 8 s long, dt 0.2 s -> k = 5 frames, 41 states
  const std::vector<VehicleTrack> tracks = {track(1, 400, 150, 3, +1, +1)};
  const std::vector<IntentWindow> w = extractWindows(tracks, o);
  REQUIRE(w.size() == 1);
  CHECK(w[0].intent == Intent::Left);
  CHECK(w[0].frame_step == 5);
  CHECK(w[0].dt == Approx(0.2));
  CHECK(w[0].first_frame == 100 + 150 - 100);  // 4 s = 100 frames before the crossing frame
  CHECK(w[0].crossing_step == 20);
  REQUIRE(w[0].x.size() == 41);
  // Origin at the window's start (frame index 50: t0 = 2 s); p_y(t) - p_y(t0) = 0.1 (t^2 - t0^2).
  CHECK(w[0].x[0][0] == 0.0);
  CHECK(w[0].x[0][2] == 0.0);
  const double t0 = 2.0, t = 2.0 + 10 * 0.2;
  CHECK(w[0].x[10][0] == Approx(30 * (t - t0)));
  CHECK(w[0].x[10][1] == Approx(30));
  CHECK(w[0].x[10][2] == Approx(0.1 * (t * t - t0 * t0)));
  CHECK(w[0].x[10][3] == Approx(0.2 * t));
}

TEST_CASE("windows: the side of a lane change follows the lane numbering", "[extraction]") {
  WindowOptions o;
  // Lane id up with left_lane_step +1 (highD direction 1): left; with -1 (direction 2): right.
  CHECK(extractWindows({track(1, 400, 150, 3, +1, +1)}, o)[0].intent == Intent::Left);
  CHECK(extractWindows({track(1, 400, 150, 3, +1, -1)}, o)[0].intent == Intent::Right);
  CHECK(extractWindows({track(1, 400, 150, 3, -1, -1)}, o)[0].intent == Intent::Left);
  CHECK(extractWindows({track(1, 400, 150, 3, -1, +1)}, o)[0].intent == Intent::Right);
}

TEST_CASE("windows: too close to the track's ends, or a second change inside, gives no window", "[extraction]") {
  WindowOptions o;
  CHECK(extractWindows({track(1, 400, 50, 3, +1, +1)}, o).empty());    // 4 s before is before the track
  CHECK(extractWindows({track(1, 250, 150, 3, +1, +1)}, o).empty());   // ends at index 250: past the track
  VehicleTrack t = track(1, 400, 150, 3, +1, +1);
  for (int k = 200; k < 400; ++k) t.lane[k] = 5;                        // a second change 2 s later
  CHECK(extractWindows({t}, o).empty());
  // A lane-changing track never gives a lane-keeping window.
  for (const IntentWindow& w : extractWindows({track(1, 400, 150, 3, +1, +1)}, o)) CHECK(w.intent != Intent::Keep);
}

TEST_CASE("windows: lane keeping at a seeded offset of the same length", "[extraction]") {
  WindowOptions o;
  const std::vector<VehicleTrack> tracks = {track(4, 500, -1, 2, 0, 1)};
  const std::vector<IntentWindow> a = extractWindows(tracks, o);
  REQUIRE(a.size() == 1);
  CHECK(a[0].intent == Intent::Keep);
  CHECK(a[0].x.size() == 41);
  CHECK(a[0].first_frame >= 100);
  CHECK(a[0].first_frame + 40 * 5 <= 599);
  CHECK(extractWindows(tracks, o)[0].first_frame == a[0].first_frame);  // reproducible
  std::set<int> starts;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    o.seed = seed;
    starts.insert(extractWindows(tracks, o)[0].first_frame);
  }
  CHECK(starts.size() > 1);  // the seed moves it
}

TEST_CASE("windows: dt must be a multiple of the frame period", "[extraction]") {
  WindowOptions o;
  o.dt = 0.05;  // 1.25 frames at 25 Hz
  CHECK_THROWS_AS(extractWindows({track(1, 400, 150, 3, 1, 1)}, o), discern::core::InputError);
}

TEST_CASE("samples: accelerations from velocity differences, f^c inputs, noise bounds", "[extraction]") {
  WindowOptions o;
  const std::vector<IntentWindow> w = extractWindows({track(1, 400, 150, 3, +1, +1)}, o);
  NoiseBounds noise;
  noise.pos = 0.03;
  noise.vel = 0.02;
  const IntentSamples s = buildSamples({&w[0]}, noise);
  REQUIRE(s.fx.size() == 40);
  REQUIRE(s.fc.size() == 41);
  // v_y = 0.2 t: (v_y(t + dt) - v_y(t)) / dt = 0.2 exactly up to rounding; v_x constant: 0.
  for (std::size_t j = 0; j < s.fy.size(); ++j) {
    CHECK(s.fy.p(j) == Approx(0.2).margin(1e-9));
    CHECK(s.fx.p(j) == Approx(0.0).margin(1e-9));
    CHECK(s.fx.epsP(j) == Approx(2 * 0.02 / 0.2));
  }
  // f^c: q = (p_x, v_x, v_y), p = p_y.
  CHECK(s.fc.q(5)[0] == w[0].x[5][0]);
  CHECK(s.fc.q(5)[1] == w[0].x[5][1]);
  CHECK(s.fc.q(5)[2] == w[0].x[5][3]);
  CHECK(s.fc.p(5) == w[0].x[5][2]);
  CHECK(s.fc.epsP(5) == 0.03);
  CHECK(s.q_noise_x == std::array<double, 4>{0.03, 0.02, 0.03, 0.02});
  CHECK(s.q_noise_c == std::array<double, 3>{0.03, 0.02, 0.02});
}

TEST_CASE("split: by vehicle, seeded, every vehicle on one side", "[extraction]") {
  WindowOptions o;
  std::vector<VehicleTrack> tracks;
  for (int i = 0; i < 20; ++i) tracks.push_back(track(i + 1, 400, i % 2 ? 150 : -1, 3, 1, 1));
  const std::vector<IntentWindow> w = extractWindows(tracks, o);
  SplitOptions so;
  so.test_fraction = 0.3;
  const Split a = splitByVehicle(w, so), b = splitByVehicle(w, so);
  std::set<std::string> train, test;
  for (int i = 0; i < kIntents; ++i) {
    for (const IntentWindow* x : a.train[i]) train.insert(x->vehicle);
    for (const IntentWindow* x : a.test[i]) test.insert(x->vehicle);
    CHECK(a.train[i] == b.train[i]);
  }
  for (const std::string& v : test) CHECK(train.count(v) == 0);
  CHECK(train.size() + test.size() == 20);
  CHECK(a.test[static_cast<int>(Intent::Left)].size() == 3);  // ceil(0.3 * 10)
  CHECK(a.test[static_cast<int>(Intent::Keep)].size() == 3);
  so.seed = 99;
  const Split c = splitByVehicle(w, so);
  bool differs = false;
  for (int i = 0; i < kIntents; ++i) differs = differs || c.test[i] != a.test[i];
  CHECK(differs);
}
