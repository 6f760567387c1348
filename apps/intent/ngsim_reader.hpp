#pragma once
/// \file ngsim_reader.hpp
/// Reader of the NGSIM vehicle trajectory format (US-101, I-80, Lankershim, Peachtree; the
/// columns Vehicle_ID, Frame_ID, Local_X, Local_Y, v_Length, v_Width, v_Vel, v_Acc, Lane_ID,
/// found by header name; comma- or blank-separated) into VehicleTracks in the driver's frame.
/// Conventions: 10 Hz, feet and ft/s; Local_Y runs along the direction of travel and Local_X
/// across it, to the right, both of the front centre of the vehicle; Lane_ID 1 is the leftmost
/// lane, so a decreasing Lane_ID is a left lane change (left_lane_step = -1).
/// Conversion (0.3048 m per foot): p_x = (Local_Y - v_Length / 2) ft (centre), p_y = -Local_X ft;
/// NGSIM has the speed but no velocity components, so v_x and v_y are central differences of
/// the positions (one-sided at the ends), a_x = v_Acc along the path, a_y NaN.
/// Checks: rows of one vehicle with consecutive Frame_IDs (any order in the file), finite numbers.
#include <string>
#include <vector>

#include "apps/intent/vehicle_track.hpp"

namespace discern::apps::intent {

inline constexpr double kFeet = 0.3048;      ///< metres per foot
inline constexpr double kNgsimFrameRate = 10.0;

std::vector<VehicleTrack> readNgsim(const std::string& path);

}  // namespace discern::apps::intent
