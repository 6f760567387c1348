#include "discrimination/invalidation.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/stopwatch.hpp"
#include "discrimination/horizon_builder.hpp"

namespace discern::discrimination {

namespace {

void checkOutputs(const InclusionModel& m, const Matrix& y) {
  if (y.cols() != m.outputDim())
    throw core::InputError("model " + m.name, 0, "outputs",
                           "the data has " + std::to_string(y.cols()) + " outputs, the model " +
                               std::to_string(m.outputDim()));
  if (y.rows() < 1) throw core::InputError("model " + m.name, 0, "T", "empty output window");
}

core::Model buildWithBoxes(const InclusionModel& m, const Matrix& y, const HorizonOptions& opt,
                           SolveRecord& rec, const std::vector<Box>* start,
                           std::vector<Box>* boxes_out) {
  checkOutputs(m, y);
  const int T = static_cast<int>(y.rows());
  rec.T = T;
  const core::Stopwatch watch;
  const std::string name = "invalidate_" + m.name + "_T" + std::to_string(T);
  const OutputWindow window{y};
  const HorizonBoxes boxes = tightenSingle(m, T, &window, opt.tightening, start);
  if (boxes_out) *boxes_out = boxes.x;
  if (boxes.empty) {
    markPropagationInfeasible(rec);
    rec.build_seconds = watch.seconds();
    return infeasiblePlaceholder(name);
  }
  HorizonBuilder builder(opt, rec, name);
  const StateColumns x = builder.addCopy(m, boxes, "A");
  builder.addMeasuredOutputs(m, x, y);
  core::Model model = builder.finish();
  rec.build_seconds = watch.seconds();
  return model;
}

}  // namespace

core::Model buildInvalidationMilp(const InclusionModel& m, const Matrix& y,
                                  const HorizonOptions& opt, SolveRecord* record) {
  SolveRecord local;
  return buildWithBoxes(m, y, opt, record ? *record : local, nullptr, nullptr);
}

SolveRecord checkConsistent(const InclusionModel& m, const Matrix& y, const HorizonOptions& opt,
                            const std::vector<Box>* start, std::vector<Box>* boxes_out) {
  std::string file = "invalidate_" + m.name + "_T" + std::to_string(y.rows());
  for (char& c : file)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
  return buildAndSolve(
      [&](const HorizonOptions& o, SolveRecord& rec) {
        return buildWithBoxes(m, y, o, rec, start, boxes_out);
      },
      opt, file);
}

std::vector<int> findModels(const std::vector<InclusionModel>& models, const Matrix& y,
                            const HorizonOptions& opt, std::vector<SolveRecord>* records) {
  std::vector<int> valid;
  if (records) records->clear();
  for (int l = 0; l < static_cast<int>(models.size()); ++l) {
    SolveRecord r = checkConsistent(models[l], y, opt);
    if (r.answer != Feasibility::Infeasible) valid.push_back(l);  // Alg. 4 lines 4-6
    if (records) records->push_back(r);
  }
  return valid;
}

const char* toString(Verdict v) {
  switch (v) {
    case Verdict::Consistent: return "consistent";
    case Verdict::InconsistentDynamics: return "inconsistent dynamics";
    case Verdict::OutsideDomain: return "outside its domain";
  }
  return "unknown";
}

const char* shortName(Verdict v) {
  switch (v) {
    case Verdict::Consistent: return "consistent";
    case Verdict::InconsistentDynamics: return "dynamics";
    case Verdict::OutsideDomain: return "domain";
  }
  return "unknown";
}

Verdict verdictOf(Feasibility answer, const std::vector<DomainStatus>& steps, int first, int last) {
  if (answer != Feasibility::Infeasible) return Verdict::Consistent;  // never dropped without a proof
  for (int t = first; t <= last; ++t)
    if (steps[static_cast<std::size_t>(t)] != DomainStatus::Inside) return Verdict::OutsideDomain;
  return Verdict::InconsistentDynamics;
}

Judgement judgeModel(const InclusionModel& m, const Matrix& y, const HorizonOptions& opt,
                     const DomainCheckOptions& domain) {
  Judgement j;
  j.record = checkConsistent(m, y, opt);
  j.steps = domainStatus(m, y, opt, domain);
  for (DomainStatus s : j.steps)
    (s == DomainStatus::Inside ? j.inside : s == DomainStatus::Edge ? j.edge : j.outside)++;
  j.verdict = verdictOf(j.record.answer, j.steps, 0, static_cast<int>(y.rows()) - 1);
  return j;
}

std::vector<Judgement> judgeModels(const std::vector<InclusionModel>& models, const Matrix& y,
                                   const HorizonOptions& opt, const DomainCheckOptions& domain) {
  std::vector<Judgement> out;
  for (const InclusionModel& m : models) out.push_back(judgeModel(m, y, opt, domain));
  return out;
}

int firstInvalidatingStep(const InclusionModel& m, const Matrix& y, const HorizonOptions& opt) {
  HorizonOptions quiet = opt;
  quiet.export_mps_dir.clear();
  auto invalid = [&](long rows) {
    return checkConsistent(m, y.topRows(rows), quiet).answer == Feasibility::Infeasible;
  };
  if (!invalid(y.rows())) return -1;
  long lo = 0, hi = y.rows();  // prefix of lo rows consistent (0: empty), of hi rows invalid
  while (hi - lo > 1) {
    const long mid = lo + (hi - lo) / 2;
    (invalid(mid) ? hi : lo) = mid;
  }
  return static_cast<int>(hi - 1);
}

OnlineResult runOnline(const std::vector<InclusionModel>& models, const Matrix& y,
                       const OnlineOptions& opt) {
  if (opt.window == Window::Sliding && opt.T < 1)
    throw core::InputError({}, 0, "window", "window length must be at least 1");
  for (const InclusionModel& m : models) checkOutputs(m, y);
  const core::Stopwatch watch;
  const int L = static_cast<int>(models.size());
  const int N = static_cast<int>(y.rows());
  OnlineResult res;
  res.flags.assign(L, std::vector<int>(N, 1));
  res.t_max.assign(L, -1);
  res.records.assign(L, {});
  res.verdicts.assign(L, std::vector<Verdict>(N, Verdict::Consistent));
  res.reason.assign(L, Verdict::Consistent);
  res.domain.assign(L, {});
  core::parallelForEach(L, opt.threads, [&](int l) {
    res.domain[l] = domainStatus(models[l], y, opt.horizon, opt.domain);
  });
  std::vector<std::vector<Box>> previous(L);  // AllData: boxes of the last window (reuse)
  std::vector<char> invalid(L, 0);
  for (int t = 0; t < N; ++t) {
    const int first = opt.window == Window::AllData ? 0 : std::max(0, t - opt.T + 1);
    const Matrix window = y.middleRows(first, t - first + 1);
    core::parallelForEach(L, opt.threads, [&](int l) {
      if (opt.window == Window::AllData && invalid[l]) {
        res.flags[l][t] = 0;  // a longer window only adds constraints: stays invalidated
        res.verdicts[l][t] = res.verdicts[l][t - 1];
        return;
      }
      const bool reuse = opt.window == Window::AllData && !previous[l].empty();
      std::vector<Box> boxes;
      SolveRecord r = checkConsistent(models[l], window, opt.horizon,
                                      reuse ? &previous[l] : nullptr, &boxes);
      if (opt.window == Window::AllData) previous[l] = std::move(boxes);
      res.flags[l][t] = r.answer == Feasibility::Infeasible ? 0 : 1;
      res.verdicts[l][t] = verdictOf(r.answer, res.domain[l], first, t);
      if (res.flags[l][t] == 0) invalid[l] = 1;
      res.records[l].push_back(r);
    });
    for (int l = 0; l < L; ++l)
      if (res.flags[l][t] == 0 && res.t_max[l] < 0) {
        res.t_max[l] = t;
        res.reason[l] = res.verdicts[l][t];
      }
    if (opt.progress) {
      std::string line = "t=" + std::to_string(t) + " flags=";
      for (int l = 0; l < L; ++l) line += (l ? "," : "") + std::to_string(res.flags[l][t]);
      opt.progress(line);
    }
  }
  res.seconds = watch.seconds();
  return res;
}

}  // namespace discern::discrimination
