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
///
/// What is read strictly, as the CPLEX LP format defines it (IBM, "CPLEX File Formats: LP file
/// format"), so that no file is read as a different model:
///  - names: at most 255 characters, letters, digits and !"#$%&()/,.;?@_`'{}|~, not starting
///    with a digit or a period; any other character is an error ("x^2" is not a name);
///  - numbers: the whole word is the number (3.0.1 is an error, 2x is 2 times x), and a value
///    out of the range of double (1e400) is an error;
///  - terms after the first start with + or - ("c: x1 x2 <= 10" is an error, not x1 + x2);
///  - a constraint ends with its right-hand side; the next one starts on a new line;
///  - quadratic terms ([ ... ], ^, *), semi-continuous, lazy-constraint, user-cut,
///    general-constraint and piecewise-linear sections are rejected as not supported.
/// Errors throw core::InputError naming the file, the line, the column and the field.
#include <string>

#include "core/model.hpp"

namespace discern::core {

/// Reads an LP file (plain or gzip'd).
Model readLp(const std::string& path);
/// Parses LP text; `source_name` is used in error messages.
Model readLpString(const std::string& text, const std::string& source_name = "<string>");

}  // namespace discern::core
