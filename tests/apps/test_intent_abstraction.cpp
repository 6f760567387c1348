// The abstraction stage on the vehicle data sets: for f^x, f^y, f^c of each intent of the built-in
// highway, the piecewise-affine abstraction with 4 pieces along p_x sandwiches the data-driven
// bounds (checkSoundness, largest violation <= 1e-9), cross-checked at every training point with a
// brute-force evaluation of Prop. 1; the scaled input noise is the hand-computed norm.
#include <string>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "apps/intent/highd_reader.hpp"
#include "apps/intent/highway_generator.hpp"
#include "apps/intent/intent_abstraction.hpp"
#include "apps/intent/intent_samples.hpp"
#include "apps/intent/intent_windows.hpp"
#include "tests/support/temp_dir.hpp"

using namespace discern::apps::intent;
namespace fs = std::filesystem;

namespace {

std::vector<IntentWindow> vehicleWindows() {
  HighwayOptions h;
  h.vehicles = 45;
  h.seed = 3;
  const discern::test::TempDir dir("intent_abstraction");
  writeHighway(dir, h);
  return extractWindows(readHighd({dir}).tracks, WindowOptions{});
}

}  // namespace

TEST_CASE("vehicle data: the sandwich holds for f^x, f^y, f^c of every intent (4 pieces along p_x, fixed and refined)",
          "[intent][abstraction]") {
  const std::vector<IntentWindow> windows = vehicleWindows();
  NoiseBounds noise;
  AbstractionStageOptions o;
  o.threads = 2;
  o.refine = GENERATE(false, true);
  for (int i = 0; i < kIntents; ++i) {
    std::vector<const IntentWindow*> mine;
    for (const IntentWindow& w : windows)
      if (static_cast<int>(w.intent) == i) mine.push_back(&w);
    REQUIRE(mine.size() == 15);
    const IntentSamples s = buildSamples(mine, noise);
    const std::vector<double> nx(s.q_noise_x.begin(), s.q_noise_x.end()), nc(s.q_noise_c.begin(), s.q_noise_c.end());
    FunctionModel f[3] = {buildFunctionData("a_x", kFxInputs, s.fx, nx, o),
                          buildFunctionData("a_y", kFxInputs, s.fy, nx, o),
                          buildFunctionData("p_y", kFcInputs, s.fc, nc, o)};
    for (FunctionModel& fm : f) {
      INFO("intent " << intentName(static_cast<Intent>(i)) << " function " << fm.name << " refine " << o.refine);
      addPwa(fm, 4, o);
      if (o.refine) {
        CHECK(fm.pwa[0].regions.size() >= 4);
        CHECK(static_cast<int>(fm.pwa[0].regions.size()) <= o.max_regions);
      } else {
        CHECK(fm.pwa[0].regions.size() == 4);
      }
      CHECK(fm.soundness[0].max_violation <= 1e-9);
      CHECK(fm.soundness[0].ok);
      // eps_q in scaled inputs (inf-norm): max_k noise_k / scale_k.
      const std::vector<double>& noise_k = fm.raw.dim() == 4 ? nx : nc;
      double e = 0.0;
      for (int k = 0; k < fm.raw.dim(); ++k) e = std::max(e, noise_k[k] / fm.data.scaling.scale[k]);
      CHECK(fm.data.eps_q_scaled == Approx(e).epsilon(1e-12));
      // Independent check at every training point: scale by hand, brute-force Prop. 1 bounds.
      double band_sum = 0.0;
      std::size_t inside = 0;
      std::vector<double> q(static_cast<std::size_t>(fm.raw.dim()));
      for (std::size_t j = 0; j < fm.raw.size(); ++j) {
        for (int k = 0; k < fm.raw.dim(); ++k) q[k] = (fm.raw.q(j)[k] - fm.data.scaling.offset[k]) / fm.data.scaling.scale[k];
        double lo = 0, up = 0;
        if (!fm.pwa[0].evaluate(q.data(), lo, up)) continue;
        ++inside;
        band_sum += up - lo;
        const double lo_d = fm.data.bounds->lowerBruteForce(q.data()), up_d = fm.data.bounds->upperBruteForce(q.data());
        CHECK(lo <= lo_d + 1e-9);
        CHECK(lo_d <= up_d + 1e-9);
        CHECK(up_d <= up + 1e-9);
      }
      // The regions are shrunk to the merged (Alg. 1) points of their cell plus the margin; a raw
      // point whose cluster mean fell into the neighbouring cell can lie outside: rare.
      CHECK(inside >= fm.raw.size() - fm.raw.size() / 100);
      CHECK(fm.band_mean[0] == Approx(band_sum / static_cast<double>(inside)).epsilon(1e-9));
    }
  }
}
