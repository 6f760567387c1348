#pragma once
/// \file mps.hpp
/// MPS reader and writer (free MPS, with fallback to fixed-column fields; gzip'd files).
///
/// \code
///   discern::core::Model m = discern::core::readMps("afiro.mps.gz");
///   discern::core::writeMps(m, "out.mps");   // writes to a temporary file, then renames
/// \endcode
/// Errors throw core::InputError naming the file, the line (and column, where it matters) and the
/// field.
///
/// Reader rules (see mps_reader.cpp for the details):
///  - Sections NAME, OBJSENSE (MAX/MAXIMIZE/MIN/MINIMIZE on the same line or the next),
///    OBJNAME, ROWS, COLUMNS, RHS, RANGES, BOUNDS, SOS, INDICATORS (CPLEX: "IF row column value",
///    the row becomes an indicator constraint of the binary column), ENDATA; `*` lines and blank
///    lines skipped.
///  - Each data line is split at white space (free MPS). When that reading fails and the line has
///    a fixed-MPS layout (a name with spaces, a blank RHS/RANGES/BOUNDS set name), it is re-split
///    at the fixed MPS columns 2-3, 5-12, 15-22, 25-36, 40-47, 50-61; there every character
///    outside the section's fields must be blank (an error names the column otherwise).
///  - A number field must be a number as a whole (3.0.1 is an error) and within the range of
///    double (1e400 is an error, not infinity).
///  - The quadratic sections QUADOBJ, QMATRIX, QSECTION and QCMATRIX are rejected.
///  - The first N row is the objective, later N rows are dropped; RHS on the objective row gives
///    the objective constant -RHS. Only the first RHS/RANGES/BOUNDS set is used.
///  - Values of magnitude >= 1e30 in RHS, RANGES and BOUNDS mean infinity.
///  - Integer columns (MARKER INTORG/INTEND) without any BOUNDS entry are binary [0,1].
///  - UP (or UI) with a negative value on a column whose lower bound was not set sets lower = -inf.
///
/// Writer rules: free MPS. Whitespace inside a name is replaced by '_' (free MPS cannot hold it),
/// and a name that then collides with another gets a suffix "~k"; the objective row is renamed the
/// same way if it collides with a constraint name. A row with both bounds infinite is written as an
/// L row with RHS 1e30. Ranged rows are written as G or L rows with a RANGES entry chosen so that
/// reading the file back gives bit-identical bounds (for the rare pairs no range value can give
/// exactly, one bound is exact and the other within one ulp). Indicator constraints are written
/// as rows after the linear rows plus an INDICATORS section. Paths ending in ".gz" are gzip'd.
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
