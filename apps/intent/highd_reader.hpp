#pragma once
/// \file highd_reader.hpp
/// Reader of the highD format (highd_format.hpp) into VehicleTracks in the driver's frame:
///   centre        x_c = x + width/2,  y_c = y + height/2      (x, y: upper-left corner)
///   direction 2 (toward +x, lower lanes):  p_x = x_c,  p_y = -y_c,  v_x = xVelocity,  v_y = -yVelocity
///   direction 1 (toward -x, upper lanes):  p_x = -x_c, p_y = y_c,   v_x = -xVelocity, v_y = yVelocity
/// (image y points down, so the driver's left is -y when driving toward +x), accelerations alike;
/// laneId grows downward, so a left lane change increases it in direction 1 and decreases it in
/// direction 2 (VehicleTrack::left_lane_step = +1 / -1).
///
/// Checks (core::InputError with file, line, column): every column present, numbers finite,
/// frameRate > 0, drivingDirection 1 or 2, every track row's id listed in tracksMeta, its frames
/// consecutive and within [initialFrame, finalFrame], numFrames rows per vehicle.
#include <string>
#include <vector>

#include "apps/intent/highd_format.hpp"
#include "apps/intent/vehicle_track.hpp"

namespace discern::apps::intent {

struct HighdData {
  std::vector<HighdRecordingMeta> recordings;
  std::vector<VehicleTrack> tracks;
  std::vector<int> num_lane_changes;  ///< per track, from tracksMeta
};

/// `paths`: directories (every NN_tracks.csv in them with its two meta files) or files
/// (NN_tracks.csv, NN_tracksMeta.csv or NN_recordingMeta.csv: the recording they belong to).
/// Recordings are read once each, in the order of their NN.
HighdData readHighd(const std::vector<std::string>& paths);

/// One recording from its three files.
HighdData readHighdRecording(const std::string& tracks_csv, const std::string& tracks_meta_csv,
                             const std::string& recording_meta_csv);

/// The recording prefixes "DIR/NN_" found in `paths` (InputError if a path does not exist or
/// names no highD file).
std::vector<std::string> findHighdRecordings(const std::vector<std::string>& paths);

}  // namespace discern::apps::intent
