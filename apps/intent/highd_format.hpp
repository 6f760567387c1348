#pragma once
/// \file highd_format.hpp
/// The highD data format (Krajewski et al., 2018): per recording NN three CSV files,
///   NN_tracks.csv        one row per vehicle and frame,
///   NN_tracksMeta.csv    one row per vehicle,
///   NN_recordingMeta.csv one row: frame rate, lane markings, ...
/// Columns are found by their header names (the real highD names, listed below). Conventions:
/// (x, y) is the upper-left corner of the bounding box, y points down; `width` is the box's
/// extent along x (the vehicle's length) and `height` along y (its width); xVelocity is signed;
/// drivingDirection 1 drives toward -x (upper lanes), 2 toward +x (lower lanes); laneId grows
/// from top to bottom; 0 in a neighbour column means "none".
///
/// The plain-value mirror of the three files, used by the writer (the synthetic generator) and
/// the reader, which converts to VehicleTrack (vehicle_track.hpp).
#include <array>
#include <string>
#include <vector>

namespace discern::apps::intent {

inline constexpr std::array<const char*, 25> kHighdTrackColumns = {
    "frame", "id", "x", "y", "width", "height", "xVelocity", "yVelocity", "xAcceleration",
    "yAcceleration", "frontSightDistance", "backSightDistance", "dhw", "thw", "ttc",
    "precedingXVelocity", "precedingId", "followingId", "leftPrecedingId", "leftAlongsideId",
    "leftFollowingId", "rightPrecedingId", "rightAlongsideId", "rightFollowingId", "laneId"};
inline constexpr std::array<const char*, 16> kHighdTracksMetaColumns = {
    "id", "width", "height", "initialFrame", "finalFrame", "numFrames", "class", "drivingDirection",
    "traveledDistance", "minXVelocity", "maxXVelocity", "meanXVelocity", "minDHW", "minTHW",
    "minTTC", "numLaneChanges"};
inline constexpr std::array<const char*, 14> kHighdRecordingMetaColumns = {
    "id", "frameRate", "locationId", "speedLimit", "month", "weekDay", "startTime", "duration",
    "totalDrivenDistance", "upperLaneMarkings", "lowerLaneMarkings", "numVehicles", "numCars",
    "numTrucks"};

/// One row of NN_tracks.csv.
struct HighdTrackRow {
  int frame = 0, id = 0;
  double x = 0, y = 0, width = 0, height = 0;
  double x_velocity = 0, y_velocity = 0, x_acceleration = 0, y_acceleration = 0;
  double front_sight = 0, back_sight = 0, dhw = 0, thw = 0, ttc = 0, preceding_x_velocity = 0;
  int preceding = 0, following = 0, left_preceding = 0, left_alongside = 0, left_following = 0;
  int right_preceding = 0, right_alongside = 0, right_following = 0;
  int lane = 0;
};

/// One row of NN_tracksMeta.csv.
struct HighdTrackMeta {
  int id = 0;
  double width = 0, height = 0;
  int initial_frame = 0, final_frame = 0, num_frames = 0;
  std::string vehicle_class = "Car";
  int driving_direction = 2;
  double traveled_distance = 0, min_x_velocity = 0, max_x_velocity = 0, mean_x_velocity = 0;
  double min_dhw = -1, min_thw = -1, min_ttc = -1;
  int num_lane_changes = 0;
};

/// NN_recordingMeta.csv.
struct HighdRecordingMeta {
  int id = 1;
  double frame_rate = 25.0;
  int location_id = 1;
  double speed_limit = -1;
  std::string month = "01", week_day = "Mon", start_time = "00:00";
  double duration = 0, total_driven_distance = 0;
  std::vector<double> upper_lane_markings, lower_lane_markings;  ///< y of each marking (m)
  int num_vehicles = 0, num_cars = 0, num_trucks = 0;
};

struct HighdRecording {
  HighdRecordingMeta meta;
  std::vector<HighdTrackMeta> tracks_meta;
  std::vector<HighdTrackRow> rows;  ///< ordered by id, then frame
};

/// Writes the three files NN_*.csv into `dir` (NN = two-digit meta.id), each through a temporary
/// file renamed at the end. Throws core::InputError if a file cannot be written.
void writeHighdRecording(const std::string& dir, const HighdRecording& recording);

/// The path prefix "DIR/NN_" of recording `id`.
std::string highdPrefix(const std::string& dir, int id);

}  // namespace discern::apps::intent
