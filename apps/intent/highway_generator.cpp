#include "apps/intent/highway_generator.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"

namespace discern::apps::intent {
namespace {

/// Uniform numbers from a 64-bit Mersenne twister, mapped by hand (the std distributions are
/// implementation-defined, so they would not reproduce across standard libraries).
class Random {
 public:
  explicit Random(std::uint64_t seed) : rng_(seed) {}
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double symmetric(double half) { return uniform(-half, half); }

 private:
  std::mt19937_64 rng_;
};

enum class Plan { Left, Right, Keep };

/// Derivatives of the minimum-jerk step m(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 (0 outside [0, 1]);
/// the lateral position follows from integrating m'' (m itself is not needed).
double stepD1(double tau) { return tau <= 0 || tau >= 1 ? 0.0 : 30 * tau * tau * (1 - tau) * (1 - tau); }
double stepD2(double tau) { return tau <= 0 || tau >= 1 ? 0.0 : 60 * tau * (1 - tau) * (1 - 2 * tau); }
constexpr double kStepD1Peak = 1.875;  // m'(1/2)

/// One simulated vehicle in the driver's frame: s forward, l to the left of the rightmost lane
/// centre of its direction.
struct SimVehicle {
  int id = 0, direction = 2, entry_frame = 0, lane0 = 0;
  Plan plan = Plan::Keep;
  double length = 4.5, width = 1.8;
  std::vector<double> s, v, l, vl, ax, ay;
  std::vector<int> lane_index;  // 0 = rightmost lane
};

SimVehicle simulate(const HighwayOptions& o, Random& rnd, int id, Plan plan, int direction, int entry_frame) {
  SimVehicle veh;
  veh.id = id;
  veh.direction = direction;
  veh.entry_frame = entry_frame;
  veh.plan = plan;
  veh.length = rnd.uniform(o.car_length_min, o.car_length_max);
  veh.width = rnd.uniform(o.car_width_min, o.car_width_max);
  const int lo = plan == Plan::Right ? 1 : 0, hi = plan == Plan::Left ? o.lanes - 2 : o.lanes - 1;
  veh.lane0 = std::min(hi, lo + static_cast<int>(rnd.uniform() * (hi - lo + 1)));
  const double v0 = rnd.uniform(o.v_min, o.v_max);
  const double A = rnd.uniform(0.0, o.ax_amplitude), wx = rnd.uniform(o.ax_omega_min, o.ax_omega_max);
  const double phx = rnd.uniform(0.0, 2 * M_PI);
  const double d0 = rnd.symmetric(o.offset_max), B = rnd.uniform(0.0, o.drift_max);
  const double wl = rnd.uniform(o.drift_omega_min, o.drift_omega_max), phl = rnd.uniform(0.0, 2 * M_PI);
  const double D = rnd.uniform(o.duration_min, o.duration_max);
  const double tc = rnd.uniform(o.crossing_min, o.crossing_max);
  const double ts = tc - 0.5 * D;
  const double sigma = plan == Plan::Left ? 1.0 : plan == Plan::Right ? -1.0 : 0.0;
  const double a_lc = plan == Plan::Left ? o.ax_left : plan == Plan::Right ? o.ax_right : 0.0;
  const double W = o.lane_width, dt = 1.0 / o.frame_rate;

  double s = 0.0, v = v0;
  double l = veh.lane0 * W + d0 + B * std::sin(phl), vl = B * wl * std::cos(phl);
  for (int k = 0; s <= o.road_length; ++k) {
    const double t = k * dt, tau = (t - ts) / D;
    const double ax = -o.k_x * (v - o.v_pref) + A * std::sin(wx * t + phx) + a_lc * stepD1(tau) / kStepD1Peak;
    const double ay = -B * wl * wl * std::sin(wl * t + phl) + sigma * W * stepD2(tau) / (D * D);
    veh.s.push_back(s);
    veh.v.push_back(v);
    veh.l.push_back(l);
    veh.vl.push_back(vl);
    veh.ax.push_back(ax);
    veh.ay.push_back(ay);
    veh.lane_index.push_back(static_cast<int>(std::floor(l / W + 0.5)));
    s += v * dt;  // eq. (6) at frame level
    v += ax * dt;
    l += vl * dt;
    vl += ay * dt;
  }
  return veh;
}

struct Geometry {
  std::vector<double> upper, lower;  // markings (image y)
  double W = 3.75;
  /// Image y of the centre for lateral position l (driver's frame) in a direction.
  double imageY(int direction, double l) const {
    return direction == 1 ? upper.front() + 0.5 * W + l : lower.back() - 0.5 * W - l;
  }
  /// highD laneId of image y: the region between marking j and j+1 of all markings is j + 2.
  int laneId(double y) const {
    std::vector<double> all = upper;
    all.insert(all.end(), lower.begin(), lower.end());
    int id = 1;
    for (double m : all)
      if (y >= m) ++id;
    return id;
  }
};

Geometry geometry(const HighwayOptions& o) {
  Geometry g;
  g.W = o.lane_width;
  for (int k = 0; k <= o.lanes; ++k) g.upper.push_back(o.first_marking + k * o.lane_width);
  const double l0 = g.upper.back() + o.median;
  for (int k = 0; k <= o.lanes; ++k) g.lower.push_back(l0 + k * o.lane_width);
  return g;
}

struct Present {
  int vehicle;
  std::size_t k;  // sample index within the vehicle
};

/// Neighbour columns of highD for vehicle `me` among those present in the same frame.
void fillNeighbours(const std::vector<SimVehicle>& veh, const std::vector<Present>& here, const Present& me,
                    HighdTrackRow& row) {
  const SimVehicle& a = veh[me.vehicle];
  const double sa = a.s[me.k];
  const int la = a.lane_index[me.k];
  double best_prec = 1e300, best_foll = -1e300;
  int prec = 0, foll = 0;
  const SimVehicle* prec_v = nullptr;
  std::size_t prec_k = 0;
  struct Side {
    int preceding = 0, alongside = 0, following = 0;
    double dp = 1e300, df = -1e300;
  } left, right;
  for (const Present& p : here) {
    if (p.vehicle == me.vehicle) continue;
    const SimVehicle& b = veh[p.vehicle];
    if (b.direction != a.direction) continue;
    const double d = b.s[p.k] - sa;
    const int lb = b.lane_index[p.k];
    if (lb == la) {
      if (d > 0 && d < best_prec) best_prec = d, prec = b.id, prec_v = &b, prec_k = p.k;
      if (d <= 0 && d > best_foll) best_foll = d, foll = b.id;
    } else if (lb == la + 1 || lb == la - 1) {
      Side& side = lb == la + 1 ? left : right;
      const double half = 0.5 * (a.length + b.length);
      if (std::fabs(d) < half) side.alongside = b.id;
      else if (d > 0 && d < side.dp) side.dp = d, side.preceding = b.id;
      else if (d < 0 && d > side.df) side.df = d, side.following = b.id;
    }
  }
  row.preceding = prec;
  row.following = foll;
  row.left_preceding = left.preceding;
  row.left_alongside = left.alongside;
  row.left_following = left.following;
  row.right_preceding = right.preceding;
  row.right_alongside = right.alongside;
  row.right_following = right.following;
  if (prec_v) {
    const double gap = std::max(0.0, best_prec - 0.5 * (a.length + prec_v->length));
    const double va = a.v[me.k], vb = prec_v->v[prec_k];
    row.dhw = gap;
    row.thw = va > 0 ? gap / va : 0.0;
    row.ttc = va > vb ? gap / (va - vb) : 0.0;
    row.preceding_x_velocity = (a.direction == 2 ? 1.0 : -1.0) * vb;
  }
}

}  // namespace

void checkHighwayOptions(const HighwayOptions& o) {
  auto require = [](bool ok, const char* option, const std::string& what) {
    if (!ok) throw core::InputError({}, 0, option, what);
  };
  require(o.vehicles >= 1, "--vehicles", "expected an integer >= 1, got " + std::to_string(o.vehicles));
  require(o.recordings >= 1, "--recordings", "expected an integer >= 1, got " + std::to_string(o.recordings));
  require(o.lanes >= 2, "--lanes", "expected an integer >= 2, got " + std::to_string(o.lanes));
  for (const auto& [value, option] : {std::pair{o.frame_rate, "--frame-rate"}, {o.road_length, "--road-length"},
                                      {o.lane_width, "lane_width"}, {o.v_min, "--v-min"}, {o.v_max, "--v-max"},
                                      {o.duration_min, "--duration-min"}, {o.duration_max, "--duration-max"},
                                      {o.entry_spacing, "entry_spacing"}})
    require(std::isfinite(value) && value > 0, option, "expected a finite number > 0");
  for (const auto& [value, option] : {std::pair{o.pos_noise, "--pos-noise"}, {o.vel_noise, "--vel-noise"},
                                      {o.acc_noise, "acc_noise"}})
    require(std::isfinite(value) && value >= 0, option, "expected a finite number >= 0");
  require(o.v_min <= o.v_max, "--v-min", "must be <= --v-max");
  require(o.duration_min <= o.duration_max, "--duration-min", "must be <= --duration-max");
}

HighwaySize estimateHighwaySize(const HighwayOptions& o) {
  constexpr double kRowText = 160.0;  // bytes of a line of NN_tracks.csv
  constexpr double kSimulated = 6 * sizeof(double) + sizeof(int) + sizeof(Present);  // per frame of a vehicle
  HighwaySize size;
  const double frames_per_vehicle = std::ceil(o.road_length / (0.9 * o.v_min) * o.frame_rate) + 1.0;
  size.rows_per_recording = static_cast<double>(o.vehicles) * frames_per_vehicle;
  size.memory_bytes = size.rows_per_recording * (sizeof(HighdTrackRow) + kRowText + kSimulated);
  size.disk_bytes = size.rows_per_recording * kRowText * o.recordings;
  return size;
}

HighdRecording generateHighway(const HighwayOptions& o, int r, const HighwayProgress& progress) {
  checkHighwayOptions(o);
  Random rnd(o.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(r));
  const Geometry g = geometry(o);
  std::vector<SimVehicle> veh;
  for (int i = 0; i < o.vehicles; ++i) {
    const Plan plan = i % 3 == 0 ? Plan::Left : i % 3 == 1 ? Plan::Right : Plan::Keep;
    const int direction = rnd.uniform() < 0.5 ? 1 : 2;
    const int entry = 1 + static_cast<int>(std::lround((i * o.entry_spacing + rnd.uniform(0.0, 0.5 * o.entry_spacing)) *
                                                       o.frame_rate));
    veh.push_back(simulate(o, rnd, i + 1, plan, direction, entry));
    if (progress && (i + 1) % 1000 == 0)
      progress(fmt::format("recording {}: {} / {} vehicles simulated", r, i + 1, o.vehicles));
  }
  int last_frame = 0;
  for (const SimVehicle& v : veh) last_frame = std::max(last_frame, v.entry_frame + static_cast<int>(v.s.size()) - 1);
  std::vector<std::vector<Present>> frames(static_cast<std::size_t>(last_frame) + 1);
  for (std::size_t i = 0; i < veh.size(); ++i)
    for (std::size_t k = 0; k < veh[i].s.size(); ++k) frames[veh[i].entry_frame + k].push_back({static_cast<int>(i), k});

  HighdRecording rec;
  rec.meta.id = r;
  rec.meta.frame_rate = o.frame_rate;
  rec.meta.speed_limit = -1;
  rec.meta.upper_lane_markings = g.upper;
  rec.meta.lower_lane_markings = g.lower;
  rec.meta.duration = last_frame / o.frame_rate;
  rec.meta.num_vehicles = o.vehicles;
  rec.meta.num_cars = o.vehicles;
  for (std::size_t i = 0; i < veh.size(); ++i) {
    const SimVehicle& v = veh[i];
    const double sx = v.direction == 2 ? 1.0 : -1.0, sy = -sx;  // driver's frame -> image axes
    HighdTrackMeta m;
    m.id = v.id;
    m.width = v.length;
    m.height = v.width;
    m.initial_frame = v.entry_frame;
    m.num_frames = static_cast<int>(v.s.size());
    m.final_frame = v.entry_frame + m.num_frames - 1;
    m.driving_direction = v.direction;
    m.min_x_velocity = 1e300;
    m.max_x_velocity = 0;
    double sum_v = 0, min_dhw = 1e300;
    int prev_lane = 0;
    for (std::size_t k = 0; k < v.s.size(); ++k) {
      const int frame = v.entry_frame + static_cast<int>(k);
      HighdTrackRow row;
      row.frame = frame;
      row.id = v.id;
      const double xc = v.direction == 2 ? v.s[k] : o.road_length - v.s[k];
      const double yc = g.imageY(v.direction, v.l[k]);
      row.width = v.length;
      row.height = v.width;
      row.x = xc - 0.5 * v.length + rnd.symmetric(o.pos_noise);
      row.y = yc - 0.5 * v.width + rnd.symmetric(o.pos_noise);
      row.x_velocity = sx * v.v[k] + rnd.symmetric(o.vel_noise);
      row.y_velocity = sy * v.vl[k] + rnd.symmetric(o.vel_noise);
      row.x_acceleration = sx * v.ax[k] + rnd.symmetric(o.acc_noise);
      row.y_acceleration = sy * v.ay[k] + rnd.symmetric(o.acc_noise);
      row.front_sight = o.road_length - v.s[k];
      row.back_sight = v.s[k];
      row.lane = g.laneId(yc);
      fillNeighbours(veh, frames[frame], {static_cast<int>(i), k}, row);
      if (row.preceding) min_dhw = std::min(min_dhw, row.dhw);
      if (k > 0 && row.lane != prev_lane) ++m.num_lane_changes;
      prev_lane = row.lane;
      m.min_x_velocity = std::min(m.min_x_velocity, std::fabs(row.x_velocity));
      m.max_x_velocity = std::max(m.max_x_velocity, std::fabs(row.x_velocity));
      sum_v += std::fabs(row.x_velocity);
      rec.rows.push_back(row);
    }
    m.traveled_distance = v.s.back() - v.s.front();
    m.mean_x_velocity = sum_v / static_cast<double>(v.s.size());
    m.min_dhw = min_dhw < 1e300 ? min_dhw : -1;
    rec.meta.total_driven_distance += m.traveled_distance;
    rec.tracks_meta.push_back(m);
    if (progress && (i + 1) % 1000 == 0)
      progress(fmt::format("recording {}: rows of {} / {} vehicles", r, i + 1, veh.size()));
  }
  return rec;
}

int writeHighway(const std::string& dir, const HighwayOptions& o, const HighwayProgress& progress) {
  checkHighwayOptions(o);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError(dir, 0, {}, "cannot create folder: " + ec.message());
  for (int r = 1; r <= o.recordings; ++r) {
    const HighdRecording rec = generateHighway(o, r, progress);
    if (progress) progress(fmt::format("recording {}: writing {} rows", r, rec.rows.size()));
    writeHighdRecording(dir, rec);
    if (progress) progress(fmt::format("recording {} / {} written", r, o.recordings));
  }
  return 3 * o.recordings;
}

}  // namespace discern::apps::intent
