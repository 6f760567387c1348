// The intent pipeline end to end on a small built-in data set (one N): every held-out
// trajectory is identified as its true intent, left ambiguous, or outside its model's domain,
// never wrong (soundness: a true model dropped inside its domain); two code paths
// agree: the online flags of Alg. 4 with all data (runOnline) at the last step and Thm 2 on the
// whole trajectory (findModels); the detection searches are consistent with their tries.
#include <string>
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "tests/apps/small_intent.hpp"
#include "apps/intent/intent_pipeline.hpp"
#include "tests/support/temp_dir.hpp"

using namespace discern::apps::intent;
namespace dd = discern::discrimination;

TEST_CASE("intent pipeline: sound identification, online flags agree with Thm 2 on the whole trajectory", "[intent]") {
  const discern::test::TempDir out("intent_pipeline");
  IntentOptions o = discern::test::smallIntentOptions(out, 36, 5);
  o.compare_paper = false;  // the paper's variant beside is not what this checks
  const IntentRun run = runIntentPipeline(o);

  REQUIRE(run.pairs.size() == 3);
  REQUIRE(run.online.size() == 3);
  REQUIRE(!run.identification.empty());
  CHECK(run.dt == Approx(0.2));
  long own_steps[kIntents] = {0, 0, 0};
  for (const Identification& id : run.identification) {
    INFO("window " << id.window << " intent " << intentName(id.intent));
    const int i = static_cast<int>(id.intent);
    const std::vector<int>& v = id.valid[0];
    const bool own = std::find(v.begin(), v.end(), i) != v.end();
    // The true model is never invalidated while the trajectory stays inside its domain: the
    // domain status of every step, recomputed here, has a step not inside whenever it is.
    const dd::Matrix y = windowOutputs(run.windows[id.window]);
    const std::vector<dd::DomainStatus> steps =
        dd::domainStatus(run.models[0][i], y, dd::HorizonOptions{}, dd::DomainCheckOptions{});
    const long inside = std::count(steps.begin(), steps.end(), dd::DomainStatus::Inside);
    CHECK(inside == id.inside[0][i]);
    if (!own) CHECK(inside < y.rows());
    CHECK(id.reasons[0][i] == (own ? dd::Verdict::Consistent : dd::Verdict::OutsideDomain));
    CHECK(id.verdict[0] == (!own ? "outside" : v.size() == 1 ? "correct" : "ambiguous"));
    own_steps[i] += y.rows();
  }
  for (int i = 0; i < kIntents; ++i) CHECK(run.coverage[0][i].own_steps == own_steps[i]);
  // The representative trajectory of each intent: flags with all data at the last step equal the
  // models not invalidated by the whole trajectory.
  for (const OnlineTrace& tr : run.online) {
    const auto it = std::find_if(run.identification.begin(), run.identification.end(),
                                 [&](const Identification& id) { return id.window == tr.window; });
    REQUIRE(it != run.identification.end());
    std::vector<int> valid_online;
    for (int l = 0; l < kIntents; ++l)
      if (tr.result[0].flags[l].back() == 1) valid_online.push_back(l);
    CHECK(valid_online == it->valid[0]);
    // t_max of a model is the first step with flag 0, and flags stay 0 after it (all data).
    for (int l = 0; l < kIntents; ++l) {
      const auto& f = tr.result[0].flags[l];
      const auto first0 = std::find(f.begin(), f.end(), 0);
      CHECK(tr.result[0].t_max[l] == (first0 == f.end() ? -1 : static_cast<int>(first0 - f.begin())));
      CHECK(std::count(first0, f.end(), 1) == 0);
    }
  }
  // A detected T: the search proved T infeasible and, when minimal, T - 1 feasible.
  for (const PairTable& p : run.pairs) {
    const dd::PairResult& d = p.detect[0];
    if (!d.detected) continue;
    bool t_infeasible = false, below_feasible = d.T == 1;
    for (const dd::SolveRecord& r : d.tries) {
      if (r.T == d.T && r.answer == dd::Feasibility::Infeasible) t_infeasible = true;
      if (r.T >= d.T - 1 && r.T < d.T && r.answer == dd::Feasibility::Feasible) below_feasible = true;
    }
    CHECK(t_infeasible);
    if (d.minimal) CHECK(below_feasible);
  }
}
