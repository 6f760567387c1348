#pragma once
/// \file highway_generator.hpp
/// The built-in data set: a synthetic highway recorded like highD (same three files, same
/// conventions), seeded and reproducible. The model (docs/intent.md has the full description):
///
/// Road: `lanes` lanes per direction of width `lane_width`, the upper ones driven toward -x
/// (drivingDirection 1), the lower ones toward +x (2), a median between, `road_length` metres
/// visible. Vehicles are independent (no interaction); each enters the visible road at an entry
/// time spaced `entry_spacing` seconds apart, in the driver's frame (s forward, l to the left):
///   longitudinal  a_x = -k_x (v_x - v_pref) + A_x sin(omega_x t + phi_x) + intent term,
///                 v_x(0) ~ U[v_min, v_max]; the intent term is a_lc * m'(tau)-shaped bump during
///                 a lane change (positive for left: overtaking, negative for right);
///   lateral       l(t) = lane centre + d_0 + B sin(omega_l t + phi_l) + sigma W m((t - t_s)/D),
///                 m(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 (minimum jerk, m = 0 for tau <= 0,
///                 1 for tau >= 1), sigma = +1 left, -1 right, 0 lane keeping, D ~ U[D_min, D_max],
///                 the crossing of the marking at t_c = t_s + D/2 ~ U[t_c_min, t_c_max];
///   integration   explicit Euler at the frame rate with a_y = l''(t) and a_x as above:
///                 v_{k+1} = v_k + a_k dt, p_{k+1} = p_k + v_k dt (eq. (6) at frame level).
/// Recorded values: the centre plus uniform noise in [-pos_noise, pos_noise] per coordinate
/// (written as the bounding box's upper-left corner), velocities with noise vel_noise,
/// accelerations with acc_noise; laneId from the (true) centre and the markings; neighbour
/// columns (preceding/following, left/right preceding/alongside/following) from the vehicles
/// present in the same frame; dhw/thw/ttc to the preceding vehicle (0 if none).
#include <cstdint>
#include <functional>
#include <string>

#include "apps/intent/highd_format.hpp"

namespace discern::apps::intent {

struct HighwayOptions {
  std::uint64_t seed = 1;
  int vehicles = 150;          ///< vehicles per recording: one third each left, right, keep
  int recordings = 1;
  double frame_rate = 25.0;
  int lanes = 3;               ///< per direction
  double lane_width = 3.75;
  double median = 1.5;         ///< gap between the two directions' inner markings
  double first_marking = 8.0;  ///< y of the topmost marking
  double road_length = 420.0;
  double entry_spacing = 1.6;  ///< seconds between entries
  double v_min = 24.0, v_max = 36.0;
  double v_pref = 30.0, k_x = 0.03;
  double ax_amplitude = 0.08, ax_omega_min = 0.2, ax_omega_max = 0.6;
  double ax_left = 0.25, ax_right = -0.15;   ///< intent term's peak (m/s^2)
  double offset_max = 0.15;    ///< |d_0|: initial offset from the lane centre
  double drift_max = 0.08;     ///< B: lateral drift amplitude
  double drift_omega_min = 0.3, drift_omega_max = 0.9;
  double duration_min = 3.0, duration_max = 8.0;  ///< lane change duration D (s)
  double crossing_min = 5.0, crossing_max = 6.0;  ///< crossing time after entry (s)
  double pos_noise = 0.02;     ///< m (bounded, uniform)
  double vel_noise = 0.01;     ///< m/s
  double acc_noise = 0.02;     ///< m/s^2
  double car_length_min = 4.2, car_length_max = 5.0, car_width_min = 1.75, car_width_max = 2.0;
};

/// Progress of the generator: a line such as "recording 1 / 2: 400 / 1500 vehicles simulated".
using HighwayProgress = std::function<void(const std::string&)>;

/// The recording number `r` (1-based) of the data set. Throws core::InputError on inconsistent
/// options (checkHighwayOptions).
HighdRecording generateHighway(const HighwayOptions& options, int r = 1, const HighwayProgress& progress = {});

/// Writes every recording into `dir` (created if needed); returns the number of files written.
int writeHighway(const std::string& dir, const HighwayOptions& options, const HighwayProgress& progress = {});

/// Throws core::InputError naming the option for inconsistent options: counts below 1 (2 lanes),
/// rates, lengths, speeds and durations not > 0, noise bounds < 0, a minimum above its maximum.
void checkHighwayOptions(const HighwayOptions& options);

/// The size of the data set before it is generated. A recording is built whole in memory (its
/// vehicles, the rows, the text of NN_tracks.csv) before it is written. A vehicle stays on the
/// road for at most road_length / v_low seconds, v_low = 0.9 v_min (the speed controller and
/// the intent term move v by less than that over a pass), one row per frame.
struct HighwaySize {
  double rows_per_recording = 0.0;
  double memory_bytes = 0.0;  ///< peak memory of one recording
  double disk_bytes = 0.0;    ///< the files of every recording
};
HighwaySize estimateHighwaySize(const HighwayOptions& options);

}  // namespace discern::apps::intent
