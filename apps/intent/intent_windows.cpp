#include "apps/intent/intent_windows.hpp"

#include <cmath>
#include <random>

#include "core/error.hpp"

namespace discern::apps::intent {

const char* intentName(Intent i) { return i == Intent::Left ? "left" : i == Intent::Right ? "right" : "keep"; }
const char* intentModel(Intent i) { return i == Intent::Left ? "I" : i == Intent::Right ? "II" : "III"; }
const char* intentTitle(Intent i) {
  return i == Intent::Left ? "Left lane change" : i == Intent::Right ? "Right lane change" : "Lane keeping";
}

int frameStep(double dt, double frame_rate) {
  const double k = dt * frame_rate;
  const long r = std::lround(k);
  if (!(dt > 0) || r < 1 || std::fabs(k - static_cast<double>(r)) > 1e-6)
    throw core::InputError("intent: the step dt = " + std::to_string(dt) + " s is not a positive multiple of the frame "
                           "period 1/" + std::to_string(frame_rate) + " s");
  return static_cast<int>(r);
}

namespace {

IntentWindow makeWindow(const VehicleTrack& t, std::size_t track, Intent intent, std::size_t start, int k, int n) {
  IntentWindow w;
  w.intent = intent;
  w.vehicle = t.key();
  w.track = track;
  w.first_frame = t.frame[start];
  w.frame_step = k;
  w.dt = k / t.frame_rate;
  for (int s = 0; s < n; ++s) {
    const std::size_t f = start + static_cast<std::size_t>(s) * k;
    w.x.push_back({t.px[f] - t.px[start], t.vx[f], t.py[f] - t.py[start], t.vy[f]});
  }
  return w;
}

/// FNV-1a: a string hash that is the same on every platform (std::hash is not).
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

bool sameLane(const VehicleTrack& t, std::size_t a, std::size_t b) {
  for (std::size_t f = a + 1; f <= b; ++f)
    if (t.lane[f] != t.lane[f - 1]) return false;
  return true;
}

}  // namespace

std::vector<IntentWindow> extractWindows(const std::vector<VehicleTrack>& tracks, const WindowOptions& o) {
  if (!(o.length > 0) || !(o.before >= 0) || o.before > o.length)
    throw core::InputError("intent: the window needs length > 0 and 0 <= before <= length");
  std::vector<IntentWindow> out;
  int k_all = 0;
  for (std::size_t ti = 0; ti < tracks.size(); ++ti) {
    const VehicleTrack& t = tracks[ti];
    if (t.size() < 2) continue;
    const int k = frameStep(o.dt, t.frame_rate);
    if (k_all && k != k_all)
      throw core::InputError(t.source, 0, {}, "recordings with different frame rates need the same step dt");
    k_all = k;
    const int n = static_cast<int>(std::lround(o.length / o.dt)) + 1;  // states per window
    const std::size_t span = static_cast<std::size_t>(n - 1) * k;      // frames covered
    const long before = std::lround(o.before * t.frame_rate);
    bool changes = false;
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (t.lane[i] == t.lane[i - 1]) continue;
      changes = true;
      const long start = static_cast<long>(i) - before;
      if (start < 0 || static_cast<std::size_t>(start) + span >= t.size()) continue;
      const std::size_t s0 = static_cast<std::size_t>(start);
      if (!sameLane(t, s0, i - 1) || !sameLane(t, i, s0 + span)) continue;
      const Intent intent = (t.lane[i] - t.lane[i - 1]) * t.left_lane_step > 0 ? Intent::Left : Intent::Right;
      IntentWindow w = makeWindow(t, ti, intent, s0, k, n);
      w.crossing_step = static_cast<int>((i - s0) / static_cast<std::size_t>(k));
      out.push_back(std::move(w));
    }
    if (changes || t.size() <= span) continue;
    // Lane keeping: one window at a seeded offset (the seed and the vehicle decide it, not the
    // order of the tracks).
    std::mt19937_64 rng(o.seed ^ (fnv1a(t.key()) * 0x9E3779B97F4A7C15ULL));
    const std::size_t room = t.size() - span;  // possible starts 0 .. room-1
    const std::size_t s0 = static_cast<std::size_t>((rng() >> 11) % room);
    out.push_back(makeWindow(t, ti, Intent::Keep, s0, k, n));
  }
  return out;
}

}  // namespace discern::apps::intent
