#pragma once
/// \file lp_format_reader.hpp
/// Reader for the CPLEX LP format (the subset written by CPLEX, SCIP and Zimpl):
///
/// \code
///   \ a comment runs from a backslash to the end of the line
///   Maximize
///    obj: 2 x + 3 y - 1          (a constant term becomes the objective constant)
///   Subject To
///    c1: x + y <= 4              (<=, =<, <, >=, =>, >, =; the right side is a signed number)
///    x - y >= -2                 (unnamed rows are called R<index>)
///    i1: b = 1 -> x + y <= 3     (indicator: binary b = 1 (or 0) implies the row)
///   Bounds
///    0 <= x <= 3     y >= -1     z free     -inf <= w <= +inf     v = 2
///   General                      (also Generals, Gen, Integer, Integers: integer columns)
///    x
///   Binary                       (also Binaries, Bin: integer columns with bounds [0,1])
///    b
///   SOS
///    s1: S1:: x:1 y:2            (name optional; member:weight pairs, may span lines)
///   End
/// \endcode
/// Section keywords (case-insensitive) must stand alone on their line. Columns are created in
/// order of first appearance with bounds [0, +inf]; "inf"/"infinity" (with a sign) are
/// infinite, and so are values of magnitude >= 1e30 in right-hand sides and bounds (as in MPS).
/// Errors throw core::InputError naming the file, the line and the field.
#include <string>

#include "core/model.hpp"

namespace discern::core {

/// Reads an LP file (plain or gzip'd).
Model readLp(const std::string& path);
/// Parses LP text; `source_name` is used in error messages.
Model readLpString(const std::string& text, const std::string& source_name = "<string>");

}  // namespace discern::core
