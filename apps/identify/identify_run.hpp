#pragma once
/// \file identify_run.hpp
/// `discern identify` in batch: every vehicle of every highD recording (highd_reader.hpp), the
/// online Algorithm 4 along each track (track_identifier.hpp), the lane-change outcomes
/// (lane_events.hpp), and the output folder:
///   NN_verdicts.csv   per recording: the verdict changes (recording, vehicle, frame, models
///                     still consistent, verdict), a row at a vehicle's first step and whenever
///                     its verdict or its set of consistent models changes;
///   NN_vehicles.csv   per recording: a row per lane change (and per lane-keeping vehicle): true
///                     intent, crossing frame, decided frame and intent, outcome, lead time;
///   summary.json, summary.md: outcomes per true intent, the accuracy over the lane changes, the
///                     lead-time distribution (median, quartiles), the throughput.
/// Tracks are independent: a work queue hands them to `threads` workers (and, under mpirun, to
/// the ranks: track_queue.hpp), and the results are written in the recordings' track order, so
/// the files do not depend on the number of threads or ranks.
///
/// \code
///   IdentifyRunOptions o;  o.data = {"highd/"};  o.threads = 2;
///   IdentifyResult r = identifyHighd(loadIntentModelSets("models").front(), o);
///   IdentifySummary s = summarize(r);
///   writeIdentifyOutputs("out", r, s);
/// \endcode
#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "apps/identify/lane_events.hpp"
#include "apps/identify/track_queue.hpp"

namespace discern::apps::identify {

struct IdentifyRunOptions {
  std::vector<std::string> data;  ///< highD folders or files
  int threads = 1;                ///< tracks in parallel (0 = hardware concurrency)
  IdentifyOptions identify;
  std::function<void(const std::string&)> progress;  ///< a line per recording; empty = silent
  /// Under mpirun: the ranks share the tracks (track_queue.hpp) and rank 0 alone gets the
  /// results; nullptr = this process alone.
  const MpiRanks* mpi = nullptr;
};

struct TrackResult {
  std::vector<StepVerdict> steps;
  std::vector<LaneEvent> events;
};

struct IdentifyResult {
  const IntentModelSet* set = nullptr;
  std::vector<intent::VehicleTrack> tracks;  ///< in the order of the recordings
  std::vector<TrackResult> results;          ///< per track
  int window = 0;                            ///< W used (steps)
  int threads = 1;                           ///< per rank
  int ranks = 1;                             ///< MPI ranks (1 without mpirun)
  long vehicle_steps = 0;                    ///< model steps judged over all tracks
  long vehicle_frames = 0;                   ///< rows of the tracks
  double seconds = 0.0;                      ///< wall time of the identification
};

/// The verdict changes of one track as CSV rows "recording,vehicle,frame,consistent,verdict".
std::vector<std::string> verdictChangeRows(const intent::VehicleTrack& track, const std::vector<StepVerdict>& steps);
inline constexpr const char* kVerdictHeader = "recording,vehicle,frame,consistent,verdict";

/// On a rank other than 0 of an MPI run, `results` is empty (rank 0 has them).
IdentifyResult identifyHighd(const IntentModelSet& set, const IdentifyRunOptions& options);

/// A TrackResult as doubles (every integer of it is exact in a double) and back: what a rank
/// sends to rank 0.
std::vector<double> packTrackResult(const TrackResult& r);
TrackResult unpackTrackResult(const std::vector<double>& packed);

/// Outcome counts and the lead-time distribution.
struct IdentifySummary {
  /// [true intent][outcome]: outcomes in the order of kOutcomes
  std::array<std::array<long, 5>, intent::kIntents> counts{};
  long lane_changes = 0, lane_changes_correct = 0;
  std::vector<double> lead_seconds;  ///< of the correct lane changes, sorted
  long own_dynamics_steps = 0;       ///< steps of the events whose true model was dropped for its dynamics
  double accuracy() const { return lane_changes ? static_cast<double>(lane_changes_correct) / lane_changes : 0.0; }
  long wrong() const;
};
inline constexpr std::array<const char*, 5> kOutcomes = {"correct", "ambiguous", "outside", "wrong", "unobserved"};

IdentifySummary summarize(const IdentifyResult& result);

/// The p-quantile of sorted values (linear interpolation between order statistics); NaN if empty.
double quantile(const std::vector<double>& sorted, double p);

/// Writes the output folder (created); every file atomically. Returns summary.md's text.
std::string writeIdentifyOutputs(const std::string& out, const IdentifyResult& result, const IdentifySummary& summary);

}  // namespace discern::apps::identify
