// `discern identify` in batch (apps/identify/identify_run.hpp) on a generated recording that
// the models were not learned from: every lane change is identified correctly, left ambiguous
// or outside the models' domains, never wrong; the per-step verdicts are those of runOnline
// (Algorithm 4, discrimination/invalidation.hpp) run directly on the same normalized windows of
// the track, cut out here independently; the files do not depend on the number of threads; the
// live feed (follow_feed.hpp) gives the same verdict changes as the batch.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/apps/small_intent.hpp"
#include "apps/identify/follow_feed.hpp"
#include "apps/identify/identify_run.hpp"
#include "apps/intent/highway_generator.hpp"
#include "core/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace discern::apps;
namespace dd = discern::discrimination;

namespace {

/// Models learned on a small built-in highway (seed 3), once for the file.
const identify::IntentModelSet& models() {
  static const identify::IntentModelSet set = [] {
    const discern::test::TempDir out("identify_models");
    const intent::IntentOptions o = discern::test::smallIntentOptions(out, 24, 3);
    const intent::IntentRun run = intent::runIntentPipeline(o);
    return identify::modelSetOf(run, 0);
  }();
  return set;
}

/// The rows of one track at the model steps, the last W of them normalized at the first
/// (intent_windows.hpp), written out here from the track's columns.
dd::Matrix windowAt(const intent::VehicleTrack& t, int k, int step, int W) {
  const int first = std::max(0, step - W + 1);
  dd::Matrix y(step - first + 1, 4);
  const std::size_t i0 = static_cast<std::size_t>(first * k);
  for (int s = first; s <= step; ++s) {
    const std::size_t i = static_cast<std::size_t>(s * k);
    y.row(s - first) << t.px[i] - t.px[i0], t.vx[i], t.py[i] - t.py[i0], t.vy[i];
  }
  return y;
}

}  // namespace

TEST_CASE("identify: every lane change correct, ambiguous or outside; steps agree with runOnline", "[identify]") {
  const identify::IntentModelSet& set = models();
  const discern::test::TempDir dir("identify_data");
  intent::HighwayOptions h;
  h.seed = 11;
  h.vehicles = 6;
  intent::writeHighway(dir.path() + "/data", h);

  identify::IdentifyRunOptions o;
  o.data = {dir.path() + "/data"};
  o.threads = 2;
  const identify::IdentifyResult r = identify::identifyHighd(set, o);
  REQUIRE(r.tracks.size() == 6);
  const identify::IdentifySummary s = identify::summarize(r);
  CHECK(s.lane_changes == 4);  // vehicles plan left, right, keep in turn
  CHECK(s.wrong() == 0);
  for (const identify::TrackResult& t : r.results)
    for (const identify::LaneEvent& e : t.events) {
      INFO("vehicle " << e.vehicle << " " << intent::intentName(e.intent) << ": " << e.outcome);
      CHECK((e.outcome == "correct" || e.outcome == "ambiguous" || e.outcome == "outside"));
      CHECK(e.own_dynamics == 0);
    }
  CHECK(s.lane_changes_correct > 0);

  // The verdict of a step is Algorithm 4 on its window: runOnline with all data of the window
  // gives, at its last step, the same flags and reasons. Checked at every decision and at the
  // step before it (where the verdict was not yet decided).
  dd::OnlineOptions on;
  on.window = dd::Window::AllData;
  on.threads = 1;
  on.horizon = identify::IdentifyOptions::defaultHorizon();
  int compared = 0;
  for (std::size_t k = 0; k < r.tracks.size(); ++k) {
    const intent::VehicleTrack& t = r.tracks[k];
    const int fs = intent::frameStep(set.dt, t.frame_rate);
    for (const identify::LaneEvent& e : r.results[k].events) {
      if (e.decided_frame < 0) continue;
      const int decided_step = (e.decided_frame - t.frame[0]) / fs;
      for (int step : {decided_step - 1, decided_step}) {
        if (step < 0) continue;
        const identify::StepVerdict& v = r.results[k].steps.at(static_cast<std::size_t>(step));
        REQUIRE(v.frame == t.frame[0] + step * fs);
        const dd::OnlineResult direct = dd::runOnline(set.models, windowAt(t, fs, step, r.window), on);
        for (int l = 0; l < intent::kIntents; ++l) {
          CHECK(direct.flags[l].back() == (v.consistent(l) ? 1 : 0));
          CHECK(direct.verdicts[l].back() == v.verdicts[l]);
        }
        ++compared;
      }
      // The decision is the first step of the interval with a single model left.
      for (const identify::StepVerdict& v : r.results[k].steps)
        if (v.frame >= e.first_frame && v.frame < e.decided_frame) CHECK(static_cast<int>(v.label) >= intent::kIntents);
    }
  }
  CHECK(compared > 0);

  // What a rank sends to rank 0 reads back to the same result.
  for (const identify::TrackResult& t : r.results) {
    const identify::TrackResult u = identify::unpackTrackResult(identify::packTrackResult(t));
    REQUIRE(u.steps.size() == t.steps.size());
    for (std::size_t k = 0; k < t.steps.size(); ++k) {
      CHECK(u.steps[k].frame == t.steps[k].frame);
      CHECK(u.steps[k].step == t.steps[k].step);
      CHECK(u.steps[k].label == t.steps[k].label);
      CHECK(u.steps[k].verdicts == t.steps[k].verdicts);
    }
    REQUIRE(u.events.size() == t.events.size());
    for (std::size_t k = 0; k < t.events.size(); ++k) {
      CHECK(u.events[k].outcome == t.events[k].outcome);
      CHECK(u.events[k].decided_frame == t.events[k].decided_frame);
      CHECK(u.events[k].crossing_frame == t.events[k].crossing_frame);
      CHECK(u.events[k].lead_seconds == t.events[k].lead_seconds);
      CHECK(u.events[k].own_dynamics == t.events[k].own_dynamics);
    }
  }

  // The domain status computed for every model (not only the invalidated ones) changes no verdict.
  identify::IdentifyOptions eager;
  eager.lazy_domain = false;
  const std::vector<identify::StepVerdict> again = identify::identifyTrack(set, eager, r.tracks[1]);
  REQUIRE(again.size() == r.results[1].steps.size());
  for (std::size_t k = 0; k < again.size(); ++k) CHECK(again[k].verdicts == r.results[1].steps[k].verdicts);

  // The files are the same with one thread.
  identify::IdentifyRunOptions one = o;
  one.threads = 1;
  const identify::IdentifyResult r1 = identify::identifyHighd(set, one);
  identify::writeIdentifyOutputs(dir.path() + "/out2", r, s);
  identify::writeIdentifyOutputs(dir.path() + "/out1", r1, identify::summarize(r1));
  for (const char* f : {"01_verdicts.csv", "01_vehicles.csv"}) {
    std::ifstream a(dir.path() + "/out1/" + f), b(dir.path() + "/out2/" + f);
    std::stringstream sa, sb;
    sa << a.rdbuf();
    sb << b.rdbuf();
    CHECK(sa.str() == sb.str());
    CHECK(!sa.str().empty());
  }

  // The live feed: the tracks file in frame order gives the same verdict changes.
  const intent::HighdRecording rec = intent::generateHighway(h, 1);
  std::vector<intent::HighdTrackRow> rows = rec.rows;
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.frame < b.frame; });
  std::stringstream feed;
  feed << "frame,id,x,y,width,height,xVelocity,yVelocity,laneId\n";
  feed.precision(17);
  for (const intent::HighdTrackRow& row : rows)
    feed << row.frame << ',' << row.id << ',' << row.x << ',' << row.y << ',' << row.width << ',' << row.height << ','
         << row.x_velocity << ',' << row.y_velocity << ',' << row.lane << '\n';
  std::vector<std::string> live;
  identify::FollowOptions fo;
  const identify::FollowResult fr =
      identify::followFeed(set, fo, feed, "feed", [&](const std::string& row) { live.push_back(row); });
  std::vector<std::string> batch;
  for (std::size_t k = 0; k < r.tracks.size(); ++k)
    for (const std::string& row : identify::verdictChangeRows(r.tracks[k], r.results[k].steps)) batch.push_back(row);
  std::sort(live.begin(), live.end());
  std::sort(batch.begin(), batch.end());
  CHECK(live == batch);
  CHECK(fr.vehicle_steps == r.vehicle_steps);
  CHECK(fr.frame_ms.size() == fr.in_view.size());
}

TEST_CASE("identify: a malformed feed is rejected naming the line and the field", "[identify]") {
  const identify::IntentModelSet& set = models();
  std::stringstream feed("frame,id,x,y,width,height,xVelocity,yVelocity,laneId\n"
                         "5,1,10,20,4.5,1.8,30,0,2\n"
                         "4,1,40,20,4.5,1.8,30,0,2\n");
  CHECK_THROWS_WITH(identify::followFeed(set, {}, feed, "feed", [](const std::string&) {}),
                    Catch::Contains("feed:3") && Catch::Contains("frame"));
  std::stringstream bad("frame,id,x,y,width,height,xVelocity,yVelocity,laneId\n5,1,ten,20,4.5,1.8,30,0,2\n");
  CHECK_THROWS_WITH(identify::followFeed(set, {}, bad, "feed", [](const std::string&) {}),
                    Catch::Contains("feed:2") && Catch::Contains("'x'"));
  std::stringstream missing("frame,id,x,y,width,xVelocity,yVelocity,laneId\n");
  CHECK_THROWS_WITH(identify::followFeed(set, {}, missing, "feed", [](const std::string&) {}),
                    Catch::Contains("height"));
}
