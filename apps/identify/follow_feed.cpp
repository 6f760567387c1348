#include "apps/identify/follow_feed.hpp"

#include <algorithm>
#include <ctime>
#include <map>
#include <memory>
#include <numeric>
#include <optional>

#include <fmt/format.h>

#include "apps/identify/identify_run.hpp"
#include "apps/intent/vehicle_track.hpp"
#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/stopwatch.hpp"

namespace discern::apps::identify {
namespace {

/// Lines of a std::istream (standard input) for core::CsvReader.
class StreamLineReader : public core::LineReader {
 public:
  StreamLineReader(std::istream& in, const std::string& name) : LineReader(name), in_(in) {}
  bool next(std::string& line) override {
    if (!std::getline(in_, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++line_number_;
    return true;
  }

 private:
  std::istream& in_;
};

struct Row {
  int id = 0;
  intent::State x{};
  long line = 0;
};

struct Vehicle {
  std::unique_ptr<TrackIdentifier> identifier;
  int last_frame = 0;
  double sign = 1.0;  ///< +1 driving toward +x (direction 2), -1 toward -x
  std::string last_set;
  Label last_label = Label::Ambiguous;
  bool any = false;
};

}  // namespace

FollowResult followFeed(const IntentModelSet& set, const FollowOptions& options, std::istream& in,
                        const std::string& source, const std::function<void(const std::string&)>& emit) {
  StreamLineReader lines(in, source);
  core::CsvReader csv(lines, intent::kRecordingCsv);
  const int c_frame = csv.column("frame"), c_id = csv.column("id"), c_x = csv.column("x"), c_y = csv.column("y");
  const int c_w = csv.column("width"), c_h = csv.column("height");
  const int c_vx = csv.column("xVelocity"), c_vy = csv.column("yVelocity");
  csv.column("laneId");
  FollowResult res;
  std::map<int, Vehicle> vehicles;
  std::vector<std::pair<int, std::array<double, 6>>> pending;  // rows of the current frame
  int frame = 0;
  bool have_frame = false;

  auto flush = [&]() {
    const core::Stopwatch watch;
    const std::clock_t cpu0 = std::clock();
    std::sort(pending.begin(), pending.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Vehicle*> in_frame;
    for (const auto& [id, v] : pending) {
      auto [it, fresh] = vehicles.try_emplace(id);
      Vehicle& veh = it->second;
      if (fresh) {
        veh.sign = v[4] > 0 ? 1.0 : -1.0;  // xVelocity > 0: direction 2
        veh.identifier = std::make_unique<TrackIdentifier>(set, options.identify, options.frame_rate, frame);
      }
      veh.last_frame = frame;
      in_frame.push_back(&veh);
    }
    std::vector<std::optional<StepVerdict>> out(pending.size());
    core::parallelFor(pending.size(), options.threads, 1, [&](std::size_t begin, std::size_t end, int) {
      for (std::size_t k = begin; k < end; ++k) {
        const std::array<double, 6>& v = pending[k].second;
        const double sign = in_frame[k]->sign;
        const double xc = v[0] + 0.5 * v[2], yc = v[1] + 0.5 * v[3];
        intent::State x{};
        x[intent::kPx] = sign * xc;
        x[intent::kPy] = -sign * yc;
        x[intent::kVx] = sign * v[4];
        x[intent::kVy] = -sign * v[5];
        out[k] = in_frame[k]->identifier->push(frame, x);
      }
    });
    for (std::size_t k = 0; k < pending.size(); ++k) {
      if (!out[k]) continue;
      const StepVerdict& s = *out[k];
      Vehicle& veh = *in_frame[k];
      ++res.vehicle_steps;
      std::string set_list = s.consistentList();
      if (!veh.any || s.label != veh.last_label || set_list != veh.last_set) {
        ++res.changes;
        emit(fmt::format("{},{},{},{},{}", options.recording, pending[k].first, s.frame, set_list, labelName(s.label)));
      }
      veh.any = true;
      veh.last_label = s.label;
      veh.last_set = std::move(set_list);
    }
    res.frame_ms.push_back(watch.seconds() * 1e3);
    res.frame_cpu_ms.push_back(1e3 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC);
    res.in_view.push_back(static_cast<int>(pending.size()));
    ++res.frames;
    // A vehicle absent from this frame has left the view.
    for (auto it = vehicles.begin(); it != vehicles.end();)
      it = it->second.last_frame < frame ? vehicles.erase(it) : std::next(it);
    pending.clear();
  };

  while (csv.next()) {
    const int f = static_cast<int>(csv.integer(c_frame));
    const int id = static_cast<int>(csv.integer(c_id));
    if (have_frame && f < frame)
      throw core::InputError(source, csv.line(), "frame", fmt::format("frames must not go back ({} after {})", f, frame));
    if (have_frame && f != frame) flush();  // the frame is complete
    if (!have_frame || f != frame) frame = f, have_frame = true;
    const auto known = vehicles.find(id);
    if (known != vehicles.end() && known->second.last_frame != f - 1)
      throw core::InputError(source, csv.line(), "frame", fmt::format("vehicle {}: frames not consecutive", id));
    const double w = csv.number(c_w), h = csv.number(c_h);
    if (w <= 0 || h <= 0) throw core::InputError(source, csv.line(), w <= 0 ? "width" : "height", "must be positive");
    pending.push_back({id, {csv.number(c_x), csv.number(c_y), w, h, csv.number(c_vx), csv.number(c_vy)}});
    ++res.rows;
  }
  if (have_frame) flush();
  return res;
}

std::string followSummaryText(const FollowResult& r) {
  std::vector<double> ms = r.frame_ms, cpu = r.frame_cpu_ms;
  std::sort(ms.begin(), ms.end());
  std::sort(cpu.begin(), cpu.end());
  const double mean_view =
      r.in_view.empty() ? 0.0 : std::accumulate(r.in_view.begin(), r.in_view.end(), 0.0) / r.in_view.size();
  const int max_view = r.in_view.empty() ? 0 : *std::max_element(r.in_view.begin(), r.in_view.end());
  return fmt::format(
      "# frames {}, rows {}, vehicle-steps {}, verdict changes {}\n"
      "# latency per frame (ms): median {:.3f}, p99 {:.3f}, max {:.3f}\n"
      "# CPU per frame (ms): median {:.3f}, p99 {:.3f}, max {:.3f}\n"
      "# vehicles in view per frame: mean {:.1f}, max {}\n",
      r.frames, r.rows, r.vehicle_steps, r.changes, quantile(ms, 0.5), quantile(ms, 0.99), ms.empty() ? 0.0 : ms.back(),
      quantile(cpu, 0.5), quantile(cpu, 0.99), cpu.empty() ? 0.0 : cpu.back(), mean_view, max_view);
}

}  // namespace discern::apps::identify
