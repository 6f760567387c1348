#pragma once
/// \file exported_answers.hpp
/// The manifest of exported horizon MILPs: `answers.csv` in the export folder, one line per MPS
/// file with discern's answer, so that a solver outside discern can confirm each one
/// (benchmarks/confirm):
///     file,pair,tag,T,formulation,answer,by_propagation
/// `file` is the name inside the folder; `answer` is feasible, infeasible or unknown;
/// `by_propagation` is 1 when interval propagation decided it (the file then holds the MILP
/// before propagation). The file is written whole through a temporary name.
///
/// \code
///   std::vector<ExportedAnswer> rows;
///   rows.push_back({record, "slow/fast", "N2"});
///   writeExportedAnswers("mps", rows);
/// \endcode
#include <string>
#include <vector>

#include "discrimination/horizon_milp.hpp"

namespace discern::apps {

struct ExportedAnswer {
  discrimination::SolveRecord record;  ///< its mps_file, T, formulation, answer, by_propagation
  std::string pair;                    ///< "A/B"
  std::string tag;                     ///< e.g. "N2"
};

/// Writes `<dir>/answers.csv` for the rows that have an MPS file.
void writeExportedAnswers(const std::string& dir, const std::vector<ExportedAnswer>& rows);

}  // namespace discern::apps
