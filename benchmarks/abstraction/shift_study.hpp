#pragma once
// Two studies of discern_abstraction_bench (shift_study.cpp):
//   --shift-study      time and memory of step 5 of Algorithm 2 with Prop. 2's sigma, with the
//                      certified shift (abstraction/certified_shift.hpp), and of the adaptive
//                      refinement (abstraction/refinement.hpp) with the certified shift, on the
//                      same data, bounds and region count, per (N, n);
//   --informativeness  the band against the data-driven band over uniform points of the data
//                      box, and the share of the box the domain covers, of a smooth function
//                      with noise-free samples refined up to K regions, per input dimension.
#include <cstddef>
#include <vector>

namespace discern::bench {

struct ShiftStudyConfig {
  std::vector<std::size_t> sizes{100000, 1000000};
  std::vector<int> dims{2, 4, 6};
  int pieces = 2;           ///< per dimension: pieces^n regions, also the refinement's budget
  double resolution = 0.25;  ///< Alg. 2's grid (scaled inputs)
  int threads = 0;
};

void shiftStudy(const ShiftStudyConfig& config);

struct InformativenessConfig {
  std::vector<int> dims{1, 2, 4, 6};
  std::vector<std::size_t> sizes{400, 4000};
  int max_regions = 64;
  std::size_t box_points = 3000;
  int threads = 0;
};

void informativenessStudy(const InformativenessConfig& config);

}  // namespace discern::bench
