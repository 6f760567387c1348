#include "apps/intent/ngsim_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/csv_table.hpp"
#include "core/error.hpp"

namespace discern::apps::intent {
namespace {

struct Row {
  int frame;
  double x, y, length, width, acc;
  int lane;
  long line;
};

/// Central differences of a series sampled every dt (one-sided at the ends).
std::vector<double> differentiate(const std::vector<double>& p, double dt) {
  const std::size_t n = p.size();
  std::vector<double> v(n, 0.0);
  if (n < 2) return v;
  v[0] = (p[1] - p[0]) / dt;
  v[n - 1] = (p[n - 1] - p[n - 2]) / dt;
  for (std::size_t k = 1; k + 1 < n; ++k) v[k] = (p[k + 1] - p[k - 1]) / (2 * dt);
  return v;
}

}  // namespace

std::vector<VehicleTrack> readNgsim(const std::string& path) {
  core::CsvReader rows(path, kRecordingCsv);
  const int c_id = rows.column("Vehicle_ID"), c_frame = rows.column("Frame_ID");
  const int c_x = rows.column("Local_X"), c_y = rows.column("Local_Y");
  const int c_len = rows.column("v_Length"), c_wid = rows.column("v_Width");
  const int c_acc = rows.column("v_Acc"), c_lane = rows.column("Lane_ID");
  rows.column("v_Vel");
  std::map<int, std::vector<Row>> by_vehicle;
  while (rows.next()) {
    Row r;
    r.frame = static_cast<int>(rows.integer(c_frame));
    r.x = rows.number(c_x);
    r.y = rows.number(c_y);
    r.length = rows.number(c_len);
    r.width = rows.number(c_wid);
    r.acc = rows.number(c_acc);
    r.lane = static_cast<int>(rows.integer(c_lane));
    r.line = rows.line();
    if (r.length <= 0) throw core::InputError(path, r.line, "v_Length", "must be positive");
    by_vehicle[static_cast<int>(rows.integer(c_id))].push_back(r);
  }
  std::vector<VehicleTrack> out;
  const double dt = 1.0 / kNgsimFrameRate;
  for (auto& [id, list] : by_vehicle) {
    std::sort(list.begin(), list.end(), [](const Row& a, const Row& b) { return a.frame < b.frame; });
    VehicleTrack t;
    t.source = path;
    t.id = id;
    t.frame_rate = kNgsimFrameRate;
    t.length = list.front().length * kFeet;
    t.width = list.front().width * kFeet;
    t.left_lane_step = -1;
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (k > 0 && list[k].frame != list[k - 1].frame + 1)
        throw core::InputError(path, list[k].line, "Frame_ID",
                               "vehicle " + std::to_string(id) + ": frame " + std::to_string(list[k].frame) +
                                   " does not follow frame " + std::to_string(list[k - 1].frame));
      t.frame.push_back(list[k].frame);
      t.px.push_back((list[k].y - 0.5 * list[k].length) * kFeet);
      t.py.push_back(-list[k].x * kFeet);
      t.ax.push_back(list[k].acc * kFeet);
      t.ay.push_back(std::numeric_limits<double>::quiet_NaN());
      t.lane.push_back(list[k].lane);
    }
    t.vx = differentiate(t.px, dt);
    t.vy = differentiate(t.py, dt);
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace discern::apps::intent
