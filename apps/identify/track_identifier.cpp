#include "apps/identify/track_identifier.hpp"

#include "apps/intent/intent_windows.hpp"
#include "core/error.hpp"

namespace discern::apps::identify {
namespace dd = discern::discrimination;

const char* labelName(Label label) {
  switch (label) {
    case Label::Left: return "left";
    case Label::Right: return "right";
    case Label::Keep: return "keep";
    case Label::Ambiguous: return "ambiguous";
    case Label::Outside: return "outside";
    case Label::Inconsistent: return "inconsistent";
  }
  return "?";
}

std::string StepVerdict::consistentList() const {
  std::string out;
  for (int l = 0; l < intent::kIntents; ++l)
    if (consistent(l)) {
      if (!out.empty()) out += ';';
      out += intent::intentName(static_cast<intent::Intent>(l));
    }
  return out;
}

Label labelOf(const std::array<dd::Verdict, intent::kIntents>& verdicts) {
  int left = 0, last = -1;
  bool outside = false;
  for (int l = 0; l < intent::kIntents; ++l) {
    if (verdicts[l] == dd::Verdict::Consistent) ++left, last = l;
    if (verdicts[l] == dd::Verdict::OutsideDomain) outside = true;
  }
  if (left == 1) return static_cast<Label>(last);  // Label::Left, Right, Keep follow the intents
  if (left > 1) return Label::Ambiguous;
  return outside ? Label::Outside : Label::Inconsistent;
}

intent::State stateAt(const intent::VehicleTrack& t, std::size_t i) {
  intent::State x{};
  x[intent::kPx] = t.px[i];
  x[intent::kVx] = t.vx[i];
  x[intent::kPy] = t.py[i];
  x[intent::kVy] = t.vy[i];
  return x;
}

TrackIdentifier::TrackIdentifier(const IntentModelSet& set, const IdentifyOptions& options, double frame_rate,
                                 int first_frame)
    : set_(&set), options_(options), first_frame_(first_frame) {
  frame_step_ = intent::frameStep(set.dt, frame_rate);
  window_ = options.window > 0 ? options.window : set.windowSteps();
  if (options.window < 0) throw core::InputError("identify: the window must be at least 1 step");
}

std::optional<StepVerdict> TrackIdentifier::push(int frame, const intent::State& x) {
  if ((frame - first_frame_) % frame_step_ != 0) return std::nullopt;
  recent_.push_back(x);
  if (static_cast<int>(recent_.size()) > window_) recent_.pop_front();
  return judge(frame);
}

StepVerdict TrackIdentifier::judge(int frame) {
  // The window normalized at its first step (intent_windows.hpp): the positions relative to it.
  const int rows = static_cast<int>(recent_.size());
  y_.resize(rows, 4);
  const intent::State& origin = recent_.front();
  for (int r = 0; r < rows; ++r) {
    const intent::State& s = recent_[static_cast<std::size_t>(r)];
    y_(r, intent::kPx) = s[intent::kPx] - origin[intent::kPx];
    y_(r, intent::kVx) = s[intent::kVx];
    y_(r, intent::kPy) = s[intent::kPy] - origin[intent::kPy];
    y_(r, intent::kVy) = s[intent::kVy];
  }
  StepVerdict v;
  v.frame = frame;
  v.step = steps_++;
  for (int l = 0; l < intent::kIntents; ++l) {
    const dd::InclusionModel& m = set_->models[static_cast<std::size_t>(l)];
    const dd::SolveRecord r = dd::checkConsistent(m, y_, options_.horizon);
    // The reason of an invalidation needs the domain status of the steps (lazy: only then computed).
    const bool invalid = r.answer == dd::Feasibility::Infeasible;
    std::vector<dd::DomainStatus> status;
    if (invalid || !options_.lazy_domain) status = dd::domainStatus(m, y_, options_.horizon, options_.domain);
    v.verdicts[l] = invalid ? dd::verdictOf(r.answer, status, 0, rows - 1) : dd::Verdict::Consistent;
  }
  v.label = labelOf(v.verdicts);
  return v;
}

std::vector<StepVerdict> identifyTrack(const IntentModelSet& set, const IdentifyOptions& options,
                                       const intent::VehicleTrack& track) {
  std::vector<StepVerdict> out;
  if (track.size() == 0) return out;
  TrackIdentifier id(set, options, track.frame_rate, track.frame[0]);
  for (std::size_t i = 0; i < track.size(); ++i)
    if (std::optional<StepVerdict> v = id.push(track.frame[i], stateAt(track, i))) out.push_back(*v);
  return out;
}

}  // namespace discern::apps::identify
