#pragma once
/// \file track_identifier.hpp
/// Algorithm 4 online along one vehicle's track, with the sliding window of Theorem 2: at every
/// model step t_c (every k = dt * frame_rate frames from the track's first frame) each intent
/// model is checked against the last W steps y_{t_c-W+1..t_c} (fewer at the start of the track),
/// normalized as the training windows are (intent_windows.hpp): p_x and p_y minus their value at
/// the window's first step, so the window reads as a maneuver that began W steps ago. The
/// check is the invalidation MILP of Theorem 2 (discrimination::checkConsistent); an
/// invalidated model gets its reason from the domain status of the window's steps
/// (discrimination::domainStatus, verdictOf): *inconsistent dynamics* when every step lies inside
/// its domain, *outside its domain* otherwise.
///
/// The label of a step, from the models still consistent:
///   left / right / keep   exactly one model left;
///   ambiguous             two or three left;
///   outside               none left and some model was dropped outside its domain (the data
///                         left the domains: no model makes a claim);
///   inconsistent          none left, each dropped for its dynamics inside its domain.
///
/// \code
///   TrackIdentifier id(set, IdentifyOptions{}, track.frame_rate, track.frame[0]);
///   for (std::size_t i = 0; i < track.size(); ++i)
///     if (std::optional<StepVerdict> v = id.push(track.frame[i], stateAt(track, i))) use(*v);
///   // or at once: std::vector<StepVerdict> steps = identifyTrack(set, IdentifyOptions{}, track);
/// \endcode
#include <array>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "apps/identify/model_set.hpp"
#include "apps/intent/vehicle_track.hpp"
#include "discrimination/invalidation.hpp"

namespace discern::apps::identify {

struct IdentifyOptions {
  int window = 0;  ///< W, steps of the sliding window; 0 = the training window (IntentModelSet::windowSteps)
  discrimination::HorizonOptions horizon = defaultHorizon();  ///< limits of the invalidation MILPs
  discrimination::DomainCheckOptions domain;                  ///< the domain status of the steps
  /// The domain status of a window's steps decides only the reason of an invalidation, so it is
  /// computed for the invalidated models alone; false computes it for every model at every step
  /// (as judgeModels does; benchmarks/identify measures the difference). Same verdicts.
  bool lazy_domain = true;

  /// SOS-1 mode selection (as `discern intent`), 5 s per MILP: a limit gives "unknown", which
  /// never invalidates a model.
  static discrimination::HorizonOptions defaultHorizon() {
    discrimination::HorizonOptions h;
    h.formulation = discrimination::Formulation::Sos1;
    h.time_limit = 5.0;
    return h;
  }
};

enum class Label { Left, Right, Keep, Ambiguous, Outside, Inconsistent };
/// "left", "right", "keep", "ambiguous", "outside", "inconsistent".
const char* labelName(Label label);

/// The answer of one model step.
struct StepVerdict {
  int frame = 0;  ///< frame of the step (the newest of the window)
  int step = 0;   ///< model step along the track (0 at its first frame)
  std::array<discrimination::Verdict, intent::kIntents> verdicts{};  ///< per model I, II, III
  Label label = Label::Ambiguous;

  bool consistent(int model) const { return verdicts[model] == discrimination::Verdict::Consistent; }
  /// The consistent models' intents joined by ';' ("left;keep"), "" if none.
  std::string consistentList() const;
};

/// The label of a step from the three verdicts (see the file comment).
Label labelOf(const std::array<discrimination::Verdict, intent::kIntents>& verdicts);

/// The state of a track's row i: [p_x, v_x, p_y, v_y] in the driver's frame.
intent::State stateAt(const intent::VehicleTrack& track, std::size_t i);

class TrackIdentifier {
 public:
  /// Throws core::InputError if dt is not a multiple of the frame period or the window < 1.
  TrackIdentifier(const IntentModelSet& set, const IdentifyOptions& options, double frame_rate, int first_frame);

  /// The state of `frame` (increasing frames); a verdict when the frame is a model step.
  std::optional<StepVerdict> push(int frame, const intent::State& x);

  int frameStep() const { return frame_step_; }
  int window() const { return window_; }
  /// The normalized window the last verdict was computed on (W' x 4, W' <= W).
  const discrimination::Matrix& lastWindow() const { return y_; }

 private:
  StepVerdict judge(int frame);

  const IntentModelSet* set_;
  IdentifyOptions options_;
  int frame_step_ = 1, first_frame_ = 0, window_ = 1, steps_ = 0;
  std::deque<intent::State> recent_;  ///< the last W model-step states
  discrimination::Matrix y_;
};

/// Every model step of a track (TrackIdentifier fed with all its rows).
std::vector<StepVerdict> identifyTrack(const IntentModelSet& set, const IdentifyOptions& options,
                                       const intent::VehicleTrack& track);

}  // namespace discern::apps::identify
