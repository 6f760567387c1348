#pragma once
/// \file solution_writer.hpp
/// Writes the column values of a solve to a text file, atomically: the text goes to a temporary
/// file beside the target, which is renamed over it only when complete, so an error never leaves
/// a partial file behind.
///
/// Format: comment lines starting with '#' (source, status, objective), then one line
/// "NAME VALUE" per column, values printed with full (round-trip) precision.
#include <span>
#include <string>

#include "core/model.hpp"
#include "core/status.hpp"

namespace discern::apps {

/// Writes x (one value per column of `model`) with the status and objective of the solve that
/// found it. Throws std::runtime_error naming the path when the file cannot be written.
///
/// \code
///   writeSolutionFile("out.sol", "model.mps", model, result.status, result.objective, result.x);
/// \endcode
void writeSolutionFile(const std::string& path, const std::string& source,
                       const core::Model& model, core::Status status, double objective,
                       std::span<const double> x);

}  // namespace discern::apps
