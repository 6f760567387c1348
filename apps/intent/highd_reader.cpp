#include "apps/intent/highd_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "core/csv_table.hpp"
#include "core/error.hpp"

namespace discern::apps::intent {
namespace fs = std::filesystem;
namespace {

/// "8.51;12.59;16.43" -> {8.51, 12.59, 16.43}.
std::vector<double> parseMarkings(const core::CsvReader& rows, int col) {
  std::vector<double> out;
  const std::string& t = rows.text(col);
  std::size_t start = 0;
  while (start <= t.size()) {
    const std::size_t pos = t.find(';', start);
    const std::string part = t.substr(start, pos == std::string::npos ? std::string::npos : pos - start);
    if (!part.empty()) {
      char* end = nullptr;
      const double v = std::strtod(part.c_str(), &end);
      if (end == part.c_str() || *end != '\0' || !std::isfinite(v))
        throw core::InputError(rows.file(), rows.line(), rows.header()[col], "bad lane marking '" + part + "'");
      out.push_back(v);
    }
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return out;
}

HighdRecordingMeta readRecordingMeta(const std::string& path) {
  core::CsvReader rows(path, kRecordingCsv);
  HighdRecordingMeta m;
  const int c_id = rows.column("id"), c_rate = rows.column("frameRate");
  const int c_up = rows.column("upperLaneMarkings"), c_lo = rows.column("lowerLaneMarkings");
  if (!rows.next()) throw core::InputError(path, 0, {}, "no data row");
  m.id = static_cast<int>(rows.integer(c_id));
  m.frame_rate = rows.number(c_rate);
  if (m.frame_rate <= 0) throw core::InputError(path, rows.line(), "frameRate", "must be positive");
  m.upper_lane_markings = parseMarkings(rows, c_up);
  m.lower_lane_markings = parseMarkings(rows, c_lo);
  const int c_loc = rows.findColumn("locationId"), c_n = rows.findColumn("numVehicles");
  if (c_loc >= 0) m.location_id = static_cast<int>(rows.integer(c_loc));
  if (c_n >= 0) m.num_vehicles = static_cast<int>(rows.integer(c_n));
  return m;
}

std::map<int, HighdTrackMeta> readTracksMeta(const std::string& path) {
  core::CsvReader rows(path, kRecordingCsv);
  const int c_id = rows.column("id"), c_w = rows.column("width"), c_h = rows.column("height");
  const int c_if = rows.column("initialFrame"), c_ff = rows.column("finalFrame"), c_nf = rows.column("numFrames");
  const int c_cl = rows.column("class"), c_dd = rows.column("drivingDirection");
  const int c_lc = rows.column("numLaneChanges");
  std::map<int, HighdTrackMeta> out;
  while (rows.next()) {
    HighdTrackMeta m;
    m.id = static_cast<int>(rows.integer(c_id));
    m.width = rows.number(c_w);
    m.height = rows.number(c_h);
    m.initial_frame = static_cast<int>(rows.integer(c_if));
    m.final_frame = static_cast<int>(rows.integer(c_ff));
    m.num_frames = static_cast<int>(rows.integer(c_nf));
    m.vehicle_class = rows.text(c_cl);
    m.driving_direction = static_cast<int>(rows.integer(c_dd));
    m.num_lane_changes = static_cast<int>(rows.integer(c_lc));
    if (m.driving_direction != 1 && m.driving_direction != 2)
      throw core::InputError(path, rows.line(), "drivingDirection", "must be 1 or 2");
    if (m.final_frame < m.initial_frame || m.num_frames != m.final_frame - m.initial_frame + 1)
      throw core::InputError(path, rows.line(), "numFrames", "does not match initialFrame..finalFrame");
    if (m.width <= 0 || m.height <= 0)
      throw core::InputError(path, rows.line(), m.width <= 0 ? "width" : "height", "must be positive");
    if (!out.emplace(m.id, m).second) throw core::InputError(path, rows.line(), "id", "duplicate vehicle id");
  }
  return out;
}

}  // namespace

HighdData readHighdRecording(const std::string& tracks_csv, const std::string& tracks_meta_csv,
                             const std::string& recording_meta_csv) {
  const HighdRecordingMeta rec = readRecordingMeta(recording_meta_csv);
  const std::map<int, HighdTrackMeta> meta = readTracksMeta(tracks_meta_csv);

  core::CsvReader rows(tracks_csv, kRecordingCsv);
  const int c_frame = rows.column("frame"), c_id = rows.column("id"), c_x = rows.column("x"), c_y = rows.column("y");
  const int c_w = rows.column("width"), c_h = rows.column("height");
  const int c_vx = rows.column("xVelocity"), c_vy = rows.column("yVelocity");
  const int c_ax = rows.column("xAcceleration"), c_ay = rows.column("yAcceleration");
  const int c_lane = rows.column("laneId");
  // The neighbour columns are part of the format: required, but not used by the pipeline.
  for (const char* name : {"precedingId", "followingId", "leftPrecedingId", "leftAlongsideId", "leftFollowingId",
                           "rightPrecedingId", "rightAlongsideId", "rightFollowingId"})
    rows.column(name);

  HighdData data;
  data.recordings.push_back(rec);
  std::map<int, std::size_t> index;  // vehicle id -> track
  while (rows.next()) {
    const int id = static_cast<int>(rows.integer(c_id));
    const auto m = meta.find(id);
    if (m == meta.end()) throw core::InputError(tracks_csv, rows.line(), "id", "vehicle not in " + tracks_meta_csv);
    auto [it, fresh] = index.emplace(id, data.tracks.size());
    if (fresh) {
      VehicleTrack t;
      t.source = tracks_csv;
      t.recording = rec.id;
      t.id = id;
      t.frame_rate = rec.frame_rate;
      t.length = m->second.width;
      t.width = m->second.height;
      t.vehicle_class = m->second.vehicle_class;
      t.left_lane_step = m->second.driving_direction == 1 ? 1 : -1;
      data.tracks.push_back(std::move(t));
      data.num_lane_changes.push_back(m->second.num_lane_changes);
    }
    VehicleTrack& t = data.tracks[it->second];
    const int frame = static_cast<int>(rows.integer(c_frame));
    const int expected = t.frame.empty() ? m->second.initial_frame : t.frame.back() + 1;
    if (frame != expected)
      throw core::InputError(tracks_csv, rows.line(), "frame",
                             "vehicle " + std::to_string(id) + ": expected frame " + std::to_string(expected) +
                                 ", got " + std::to_string(frame));
    if (frame > m->second.final_frame)
      throw core::InputError(tracks_csv, rows.line(), "frame", "after finalFrame of vehicle " + std::to_string(id));
    const double w = rows.number(c_w), h = rows.number(c_h);
    if (w <= 0 || h <= 0) throw core::InputError(tracks_csv, rows.line(), w <= 0 ? "width" : "height", "must be positive");
    const double xc = rows.number(c_x) + 0.5 * w, yc = rows.number(c_y) + 0.5 * h;
    const double s = m->second.driving_direction == 2 ? 1.0 : -1.0;  // +x is forward for direction 2
    t.frame.push_back(frame);
    t.px.push_back(s * xc);
    t.py.push_back(-s * yc);
    t.vx.push_back(s * rows.number(c_vx));
    t.vy.push_back(-s * rows.number(c_vy));
    t.ax.push_back(s * rows.number(c_ax));
    t.ay.push_back(-s * rows.number(c_ay));
    t.lane.push_back(static_cast<int>(rows.integer(c_lane)));
  }
  for (std::size_t k = 0; k < data.tracks.size(); ++k) {
    const HighdTrackMeta& m = meta.at(data.tracks[k].id);
    if (static_cast<int>(data.tracks[k].size()) != m.num_frames)
      throw core::InputError(tracks_csv, rows.line(), "frame",
                             "vehicle " + std::to_string(m.id) + " has " + std::to_string(data.tracks[k].size()) +
                                 " rows, tracksMeta says numFrames = " + std::to_string(m.num_frames));
  }
  return data;
}

std::vector<std::string> findHighdRecordings(const std::vector<std::string>& paths) {
  static const std::regex name(R"((\d+)_(tracks|tracksMeta|recordingMeta)\.csv(\.gz)?)");
  std::set<std::pair<long, std::string>> found;  // (NN, prefix)
  auto addFile = [&](const fs::path& p, bool strict) {
    std::smatch m;
    const std::string file = p.filename().string();
    if (!std::regex_match(file, m, name)) {
      if (strict) throw core::InputError(p.string(), 0, {}, "not a highD file (NN_tracks.csv, NN_tracksMeta.csv, NN_recordingMeta.csv)");
      return;
    }
    found.emplace(std::stol(m[1]), (p.parent_path() / (m[1].str() + "_")).string());
  };
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      std::size_t before = found.size();
      for (const auto& e : fs::directory_iterator(path)) addFile(e.path(), false);
      if (found.size() == before) throw core::InputError(path, 0, {}, "no highD recording (NN_tracks.csv) in the folder");
    } else if (fs::exists(path, ec)) {
      addFile(fs::path(path), true);
    } else {
      throw core::InputError(path, 0, {}, "cannot open: No such file or directory");
    }
  }
  std::vector<std::string> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

HighdData readHighd(const std::vector<std::string>& paths) {
  HighdData all;
  for (const std::string& prefix : findHighdRecordings(paths)) {
    auto pick = [&](const std::string& stem) {
      const std::string plain = prefix + stem + ".csv";
      std::error_code ec;
      if (fs::exists(plain, ec) || !fs::exists(plain + ".gz", ec)) return plain;
      return plain + ".gz";
    };
    HighdData one = readHighdRecording(pick("tracks"), pick("tracksMeta"), pick("recordingMeta"));
    all.recordings.insert(all.recordings.end(), one.recordings.begin(), one.recordings.end());
    for (auto& t : one.tracks) all.tracks.push_back(std::move(t));
    all.num_lane_changes.insert(all.num_lane_changes.end(), one.num_lane_changes.begin(), one.num_lane_changes.end());
  }
  return all;
}

}  // namespace discern::apps::intent
