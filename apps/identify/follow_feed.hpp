#pragma once
/// \file follow_feed.hpp
/// `discern identify --follow`: a live feed. Rows of a highD tracks CSV (highd_format.hpp; the
/// columns frame, id, x, y, width, height, xVelocity, yVelocity, laneId are used) arrive in
/// frame order; when a frame is complete, every vehicle in it is advanced by one frame (its own
/// TrackIdentifier, track_identifier.hpp) and the verdict changes are handed out at once, in
/// the rows of NN_verdicts.csv (identify_run.hpp). Without tracksMeta the driving direction of
/// a vehicle is the sign of its first xVelocity (highD: direction 2 drives toward +x); the
/// conversion to the driver's frame is that of highd_reader.hpp. The latency of a frame is the
/// wall time from its completion to its last verdict. The vehicles of a frame are independent:
/// `threads` workers share them, and the changes are handed out in vehicle order.
///
/// \code
///   FollowOptions o;  o.frame_rate = 25;
///   FollowResult r = followFeed(set, o, std::cin, "<stdin>", [](const std::string& row) { puts(row.c_str()); });
///   std::fputs(followSummaryText(r).c_str(), stdout);
/// \endcode
#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "apps/identify/track_identifier.hpp"

namespace discern::apps::identify {

struct FollowOptions {
  IdentifyOptions identify;
  double frame_rate = 25.0;  ///< frames per second of the feed
  int recording = 1;         ///< recording id written in the rows
  int threads = 1;           ///< the vehicles of a frame in parallel (0 = hardware concurrency)
};

struct FollowResult {
  long frames = 0, rows = 0, vehicle_steps = 0, changes = 0;
  std::vector<double> frame_ms;  ///< per frame: latency (ms, wall)
  /// per frame: CPU time of the process for it (ms; with one thread the latency on an
  /// unloaded core, whatever else runs on the machine)
  std::vector<double> frame_cpu_ms;
  std::vector<int> in_view;      ///< per frame: vehicles in it
};

/// Reads the feed to its end. Throws core::InputError naming `source`, the line and the field
/// (a missing column, a bad number, frames going back, a vehicle's frames not consecutive).
FollowResult followFeed(const IntentModelSet& set, const FollowOptions& options, std::istream& in,
                        const std::string& source, const std::function<void(const std::string&)>& emit);

/// Per-frame latency (median, p99, max; wall and CPU) and vehicles in view (mean, max), as
/// printed at the end.
std::string followSummaryText(const FollowResult& result);

}  // namespace discern::apps::identify
