#pragma once
/// \file vehicle_track.hpp
/// `VehicleTrack`: one vehicle's trajectory as the intent pipeline uses it, whatever the file
/// format. Positions are those of the vehicle's centre, in the driver's frame of the road:
///     p_x forward (along the direction of travel), p_y to the driver's left,
/// in metres, velocities in m/s, accelerations in m/s^2, at the recording's frame rate. The
/// readers (highd_reader.hpp, ngsim_reader.hpp) convert their format's conventions into it.
#include <string>
#include <vector>

#include "core/csv_table.hpp"

namespace discern::apps::intent {

struct VehicleTrack {
  std::string source;   ///< file the track was read from
  int recording = 0;    ///< recording id (highD: NN of NN_tracks.csv)
  int id = 0;           ///< vehicle id within the recording
  double frame_rate = 25.0;  ///< frames per second
  double length = 0.0, width = 0.0;  ///< vehicle size (m)
  std::string vehicle_class;
  /// +1 if a lane change to the left increases the lane id, -1 if it decreases it.
  int left_lane_step = 1;
  std::vector<int> frame;
  std::vector<double> px, vx, py, vy;  ///< centre, driver's frame
  std::vector<double> ax, ay;          ///< accelerations as recorded (driver's frame)
  std::vector<int> lane;               ///< lane id per frame, as in the file

  std::size_t size() const { return frame.size(); }
  /// "recording:id", unique over a data set.
  std::string key() const { return std::to_string(recording) + ":" + std::to_string(id); }
};

/// The CSV dialect of the recordings (highD, NGSIM): ',' or, in NGSIM's text files, runs of
/// blanks between the fields; no comment lines; a row may carry more fields than the header.
inline constexpr core::CsvOptions kRecordingCsv{.delimiter = 0, .skip_comments = false, .exact_fields = false};

}  // namespace discern::apps::intent
