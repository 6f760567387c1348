// Writer of the highD format (highd_format.hpp), used by the synthetic highway generator.
// The columns the pipeline reads (x, y, width, height, velocities, accelerations) are written as
// the shortest decimal that reads back to the same double, so the recorded noise is the drawn
// noise: within the stated bounds V (--pos-noise, --vel-noise), with no rounding on top.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "apps/intent/highd_format.hpp"
#include "apps/text_file.hpp"
#include "core/error.hpp"

namespace discern::apps::intent {
namespace {

template <std::size_t N>
std::string headerLine(const std::array<const char*, N>& names) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) s += std::string(i ? "," : "") + names[i];
  return s + "\n";
}

std::string markings(const std::vector<double>& m) {
  std::string s;
  for (std::size_t i = 0; i < m.size(); ++i) s += fmt::format("{}{:.2f}", i ? ";" : "", m[i]);
  return s;
}

}  // namespace

std::string highdPrefix(const std::string& dir, int id) {
  return (std::filesystem::path(dir) / fmt::format("{:02d}_", id)).string();
}

void writeHighdRecording(const std::string& dir, const HighdRecording& rec) {
  const std::string prefix = highdPrefix(dir, rec.meta.id);
  std::string t = headerLine(kHighdTrackColumns);
  t.reserve(rec.rows.size() * 160);
  for (const HighdTrackRow& r : rec.rows)
    t += fmt::format("{},{},{},{},{},{},{},{},{},{},{:.2f},{:.2f},{:.2f},{:.2f},"
                     "{:.2f},{:.2f},{},{},{},{},{},{},{},{},{}\n",
                     r.frame, r.id, r.x, r.y, r.width, r.height, r.x_velocity, r.y_velocity, r.x_acceleration,
                     r.y_acceleration, r.front_sight, r.back_sight, r.dhw, r.thw, r.ttc, r.preceding_x_velocity,
                     r.preceding, r.following, r.left_preceding, r.left_alongside, r.left_following,
                     r.right_preceding, r.right_alongside, r.right_following, r.lane);
  std::string m = headerLine(kHighdTracksMetaColumns);
  for (const HighdTrackMeta& v : rec.tracks_meta)
    m += fmt::format("{},{:.2f},{:.2f},{},{},{},{},{},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{}\n", v.id,
                     v.width, v.height, v.initial_frame, v.final_frame, v.num_frames, v.vehicle_class,
                     v.driving_direction, v.traveled_distance, v.min_x_velocity, v.max_x_velocity,
                     v.mean_x_velocity, v.min_dhw, v.min_thw, v.min_ttc, v.num_lane_changes);
  const HighdRecordingMeta& a = rec.meta;
  std::string g = headerLine(kHighdRecordingMetaColumns);
  g += fmt::format("{},{},{},{:.2f},{},{},{},{:.2f},{:.2f},{},{},{},{},{}\n", a.id, a.frame_rate, a.location_id,
                   a.speed_limit, a.month, a.week_day, a.start_time, a.duration, a.total_driven_distance,
                   markings(a.upper_lane_markings), markings(a.lower_lane_markings), a.num_vehicles, a.num_cars,
                   a.num_trucks);
  writeTextFile(prefix + "tracks.csv", t);
  writeTextFile(prefix + "tracksMeta.csv", m);
  writeTextFile(prefix + "recordingMeta.csv", g);
}

}  // namespace discern::apps::intent
