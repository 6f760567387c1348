#pragma once
/// \file mps.hpp
/// MPS reader and writer (free MPS, with fallback to fixed-column fields; gzip'd files).
///
/// \code
///   discern::core::Model m = discern::core::readMps("afiro.mps.gz");
///   discern::core::writeMps(m, "out.mps");   // writes to a temporary file, then renames
/// \endcode
/// Errors throw core::InputError naming the file, the line and the field.
#include <string>

#include "core/model.hpp"

namespace discern::core {

/// Reads an MPS file (plain or gzip'd, detected by content).
Model readMps(const std::string& path);
/// Parses MPS text; `source_name` is used in error messages.
Model readMpsString(const std::string& text, const std::string& source_name = "<string>");
/// Writes free MPS; no partial file is left behind on failure.
void writeMps(const Model& model, const std::string& path);
/// The free-MPS text of a model.
std::string writeMpsString(const Model& model);

}  // namespace discern::core
