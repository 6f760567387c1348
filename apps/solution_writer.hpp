#pragma once
/// \file solution_writer.hpp
/// Writes the column values of a solve to a text file, atomically: the text goes to a temporary
/// file beside the target, which is renamed over it only when complete, so an error never leaves
/// a partial file behind.
///
/// Format: comment lines starting with '#' (source, status, objective), then one line
/// "NAME VALUE" per column, values printed with full (round-trip) precision.
#include <string>

#include "core/model.hpp"
#include "lp/lp_result.hpp"

namespace discern::apps {

/// Throws std::runtime_error naming the path when the file cannot be written.
void writeSolutionFile(const std::string& path, const std::string& source,
                       const core::Model& model, const lp::Result& result);

}  // namespace discern::apps
