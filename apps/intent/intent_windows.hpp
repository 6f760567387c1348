#pragma once
/// \file intent_windows.hpp
/// Extraction of intent windows from vehicle tracks, aligned on the lane change, and their
/// normalization (paper Sec. V-A).
///
/// Lane change: a frame i where the lane id differs from the previous frame's (the vehicle's
/// centre crossed the marking); left if (lane[i] - lane[i-1]) * left_lane_step > 0, right
/// otherwise. Its window starts `before` seconds before frame i and lasts `length` seconds,
/// sampled every k = round(dt * frame_rate) frames; it is kept only if it lies inside the track
/// and holds no other lane change. Lane keeping: tracks without any lane change give one window of
/// the same length at a seeded random offset. Without the alignment on the crossing, the
/// detection time would only measure how long a common trajectory can stay inside the data
/// domain.
///
/// Normalization: each window starts at the origin, p_x forward and p_y to the driver's left
/// (already so in VehicleTrack, for both driving directions, vehicle centre):
///     x_t = [p_x(t) - p_x(0), v_x(t), p_y(t) - p_y(0), v_y(t)].
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "apps/intent/vehicle_track.hpp"

namespace discern::apps::intent {

/// The three intent models of the paper: I left lane change, II right, III lane keeping.
enum class Intent { Left = 0, Right = 1, Keep = 2 };
inline constexpr int kIntents = 3;
const char* intentName(Intent i);   ///< "left", "right", "keep"
const char* intentModel(Intent i);  ///< "I", "II", "III"
const char* intentTitle(Intent i);  ///< "Left lane change", ...

struct WindowOptions {
  double before = 4.0;  ///< seconds from the window's start to the crossing
  double length = 8.0;  ///< seconds
  double dt = 0.2;      ///< step of the windows (a multiple of the frame period)
  std::uint64_t seed = 1;
};

using State = std::array<double, 4>;  ///< p_x, v_x, p_y, v_y

/// Positions of the state's components in a State (and in the vehicle models' state vector).
enum StateIndex : int { kPx = 0, kVx = 1, kPy = 2, kVy = 3 };
/// Their names, by StateIndex ("p_x", "v_x", "p_y", "v_y").
inline constexpr std::array<const char*, 4> kStateNames = {"p_x", "v_x", "p_y", "v_y"};

struct IntentWindow {
  Intent intent = Intent::Keep;
  std::string vehicle;       ///< VehicleTrack::key()
  std::size_t track = 0;     ///< index into the tracks
  int first_frame = 0;
  int frame_step = 1;        ///< k frames per step
  double dt = 0.0;           ///< k / frame_rate
  int crossing_step = -1;    ///< step of the first frame in the new lane (rounded down); -1 keep
  std::vector<State> x;      ///< normalized states, one per step
};

/// Number of frames per step for a frame rate (InputError if dt is not a positive multiple).
int frameStep(double dt, double frame_rate);

/// All windows of all tracks (in track order; the lane-change windows of a track first).
/// InputError if the tracks' frame rates give different steps.
std::vector<IntentWindow> extractWindows(const std::vector<VehicleTrack>& tracks, const WindowOptions& options);

}  // namespace discern::apps::intent
