#pragma once
/// \file lane_events.hpp
/// What the online verdicts of a track (track_identifier.hpp) say about its lane changes: per
/// lane-marking crossing (a frame whose laneId differs from the previous frame's; left or right
/// by the track's left_lane_step, as in intent_windows.hpp) and, for a track without any, one
/// lane-keeping event over the whole track.
///
/// A crossing at frame f_c is judged on the steps of its maneuver interval, the span of the
/// training windows around it: [f_c - before, f_c - before + length] (the model set's window, in
/// frames). Its intent is *decided* at the first step of the interval labelled with a single
/// intent; the outcome is
///   correct     that intent is the true one; the lead time is (f_c - decided frame) / frame rate
///               (positive: before the crossing);
///   outside     another intent, and the true model was dropped outside its domain at that step
///               (no guarantee covers it), or no step decided and the true model was dropped
///               outside its domain at every step;
///   ambiguous   no step decided and the true model was consistent at some step;
///   wrong       another intent (or none) while the true model was dropped for its dynamics with
///               every step of the window inside its domain: a failure of Theorem 2's guarantee;
///   unobserved  no model step falls into the interval (the track is too short).
/// `own_dynamics` counts the steps of the interval whose true model was dropped for its dynamics.
///
/// \code
///   std::vector<LaneEvent> e = laneEvents(track, identifyTrack(set, opt, track), set);
/// \endcode
#include <string>
#include <vector>

#include "apps/identify/track_identifier.hpp"

namespace discern::apps::identify {

struct LaneEvent {
  int recording = 0, vehicle = 0;
  intent::Intent intent = intent::Intent::Keep;  ///< the true intent
  int crossing_frame = -1;                       ///< first frame in the new lane; -1 lane keeping
  int first_frame = 0, last_frame = 0;           ///< the interval judged
  int steps = 0;                                 ///< model steps in it
  int decided_frame = -1;                        ///< -1: not decided
  Label decided = Label::Ambiguous;              ///< the single intent at decided_frame
  std::string outcome;                           ///< correct, ambiguous, outside, wrong, unobserved
  double lead_seconds = 0.0;                     ///< correct lane changes only
  int own_dynamics = 0;                          ///< steps whose true model was dropped for its dynamics
};

std::vector<LaneEvent> laneEvents(const intent::VehicleTrack& track, const std::vector<StepVerdict>& steps,
                                  const IntentModelSet& set);

}  // namespace discern::apps::identify
