#include "apps/identify/lane_events.hpp"

#include <cmath>

namespace discern::apps::identify {
namespace dd = discern::discrimination;

namespace {

/// The outcome of one event from the steps of its interval (see the header).
void judgeEvent(LaneEvent& e, const std::vector<StepVerdict>& steps, double frame_rate) {
  const int own = static_cast<int>(e.intent);
  const StepVerdict* decided = nullptr;
  const StepVerdict* first = nullptr;
  bool own_consistent = false;
  for (const StepVerdict& s : steps) {
    if (s.frame < e.first_frame || s.frame > e.last_frame) continue;
    ++e.steps;
    if (!first) first = &s;
    if (s.consistent(own)) own_consistent = true;
    if (s.verdicts[own] == dd::Verdict::InconsistentDynamics) ++e.own_dynamics;
    if (!decided && static_cast<int>(s.label) < intent::kIntents) decided = &s;
  }
  if (!first) {
    e.outcome = "unobserved";
    return;
  }
  if (decided) {
    e.decided_frame = decided->frame;
    e.decided = decided->label;
    if (static_cast<int>(decided->label) == own) {
      e.outcome = "correct";
      if (e.crossing_frame >= 0) e.lead_seconds = (e.crossing_frame - decided->frame) / frame_rate;
      return;
    }
    e.outcome = decided->verdicts[own] == dd::Verdict::OutsideDomain ? "outside" : "wrong";
    return;
  }
  if (own_consistent) {
    e.outcome = "ambiguous";
    return;
  }
  e.outcome = first->verdicts[own] == dd::Verdict::OutsideDomain ? "outside" : "wrong";
}

}  // namespace

std::vector<LaneEvent> laneEvents(const intent::VehicleTrack& track, const std::vector<StepVerdict>& steps,
                                  const IntentModelSet& set) {
  std::vector<LaneEvent> events;
  if (track.size() == 0) return events;
  const int before = static_cast<int>(std::lround(set.window_before * track.frame_rate));
  const int length = static_cast<int>(std::lround(set.window_length * track.frame_rate));
  for (std::size_t i = 1; i < track.size(); ++i) {
    if (track.lane[i] == track.lane[i - 1]) continue;
    LaneEvent e;
    e.intent = (track.lane[i] - track.lane[i - 1]) * track.left_lane_step > 0 ? intent::Intent::Left
                                                                              : intent::Intent::Right;
    e.crossing_frame = track.frame[i];
    e.first_frame = e.crossing_frame - before;
    e.last_frame = e.first_frame + length;
    events.push_back(e);
  }
  if (events.empty()) {
    LaneEvent e;
    e.first_frame = track.frame.front();
    e.last_frame = track.frame.back();
    events.push_back(e);
  }
  for (LaneEvent& e : events) {
    e.recording = track.recording;
    e.vehicle = track.id;
    judgeEvent(e, steps, track.frame_rate);
  }
  return events;
}

}  // namespace discern::apps::identify
