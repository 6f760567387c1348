/// \file mps_reader.cpp
/// MPS reader. The format, as read here:
///
///   NAME     name                    (first word after NAME; may be missing)
///   OBJSENSE [MAX|MAXIMIZE|MIN|MINIMIZE]   value on this line or on the next (indented) line
///   OBJNAME  [row]                   which N row is the objective (default: the first N row)
///   ROWS     lines "type name", type N (free/objective), E (=), L (<=), G (>=)
///   COLUMNS  lines "column row value [row value]"; a column's lines are contiguous;
///            "name 'MARKER' 'INTORG'" ... "name 'MARKER' 'INTEND'" brackets integer columns
///   RHS      lines "[set] row value [row value]"
///   RANGES   lines "[set] row value [row value]"
///   BOUNDS   lines "type [set] column [value]", type UP LO FX FR MI PL BV LI UI
///   SOS      header lines "S1 SOS name [priority]" (or S2), then member lines
///            "column weight" or "setname column weight"
///   INDICATORS  lines "IF row column value" (CPLEX): the row (E, L, G or ranged) becomes an
///            indicator constraint, imposed only when the binary column equals value (0 or 1)
///   ENDATA
///
/// Section names start in column 1, data lines with a blank. Lines starting with '*' are
/// comments. The quadratic sections (QUADOBJ, QMATRIX, QSECTION, QCMATRIX) are rejected.
///
/// A data line is first split at white space (free MPS). A number field must be one number
/// from its first character to its last (std::from_chars consumes all of it): 3.0.1 is an
/// error, and so is 1e400, out of the range of double. Only when the free split fails and the
/// line has a layout that only fixed MPS gives (a field with a blank inside: a name with
/// spaces; a blank field before a filled one: a blank RHS/RANGES/BOUNDS set name) is it cut at
/// the fixed MPS columns instead: field 1 = columns 2-3, field 2 = 5-12, field 3 = 15-22,
/// field 4 = 25-36, field 5 = 40-47, field 6 = 50-61 (1-based). In that reading every
/// character outside the fields the section uses must be blank, so that a value running past
/// its field (1e400 cut to 1e4) is an error naming the column, never a different number.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "core/error.hpp"
#include "core/line_reader.hpp"
#include "core/mps.hpp"
#include "core/name_index.hpp"

namespace discern::core {
namespace {

/// Values of at least this magnitude in RHS, RANGES and BOUNDS mean infinity.
constexpr double kMpsInfinity = 1e30;

enum class Section { None, Name, ObjSense, ObjName, Rows, Columns, Rhs, Ranges, Bounds, Sos, Indicators };

/// A data line cut into the six positional MPS fields (index 1..6; index 0 unused).
/// A blank field is an empty view.
using Fields = std::array<std::string_view, 7>;

/// Why one reading of a line failed: `slot` is the field reached (higher = got further),
/// `field` names it in the error message, `column` (1-based, 0 if not known) points at it.
struct Failure {
  int slot = 0;
  std::string field;
  std::string message;
  std::size_t column = 0;
};

/// A wrong field count in the free split counts as failing at field 2: the fixed split's failure
/// is reported instead only if it got past the first name (a line with blanks inside names).
constexpr int kCountSlot = 2;

bool isBlank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

/// Splits at runs of blanks and tabs.
void splitFree(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    const std::size_t begin = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    if (i > begin) out.push_back(line.substr(begin, i - begin));
  }
}

/// The fixed MPS columns of fields 1..6 (1-based, inclusive; index 0 unused).
constexpr int kFieldFirst[7] = {0, 2, 5, 15, 25, 40, 50};
constexpr int kFieldLast[7] = {0, 3, 12, 22, 36, 47, 61};

/// The fields a section's lines hold: ROWS 1-2, COLUMNS/RHS/RANGES 2-6, BOUNDS 1-4.
struct FieldRange {
  int first, last;
};

/// A line cut at the fixed MPS columns: the fields of `range` (the others stay empty) and the
/// first nonblank character outside them (1-based column; 0 if there is none).
struct FixedSplit {
  Fields fields{};
  std::size_t stray = 0;
};

FixedSplit splitFixed(std::string_view line, FieldRange range) {
  FixedSplit out;
  std::size_t next = 0;  // 0-based position after the last field checked
  auto checkBlank = [&](std::size_t from, std::size_t to) {  // [from, to), 0-based
    for (std::size_t i = from; i < std::min(to, line.size()) && out.stray == 0; ++i)
      if (!isBlank(line[i])) out.stray = i + 1;
  };
  for (int k = range.first; k <= range.last; ++k) {
    const std::size_t first = kFieldFirst[k] - 1, last = kFieldLast[k];  // [first, last)
    checkBlank(next, first);
    next = last;
    if (first >= line.size()) continue;
    out.fields[k] = trim(line.substr(first, std::min(last, line.size()) - first));
  }
  checkBlank(next, line.size());
  return out;
}

/// True if the fields have the layout only fixed MPS can give: a field with a blank inside
/// (a name with spaces), or a blank field before a filled one (a blank set name).
bool isFixedLayout(const Fields& f, FieldRange range) {
  bool blank_before = false;
  for (int k = range.first; k <= range.last; ++k) {
    if (f[k].find_first_of(" \t") != std::string_view::npos) return true;
    if (!f[k].empty() && blank_before) return true;
    if (f[k].empty()) blank_before = true;
  }
  return false;
}

/// The failure of a fixed reading whose line has a nonblank character at `column` (1-based)
/// outside the fields of `range`; `slot` is the first field after it. The message quotes the
/// whole word around that character and says which field it runs past, if any.
Failure strayFailure(std::string_view line, std::size_t column, FieldRange range, int slot) {
  std::size_t begin = column - 1, end = column - 1;  // the word: [begin, end), 0-based
  while (begin > 0 && !isBlank(line[begin - 1])) --begin;
  while (end < line.size() && !isBlank(line[end])) ++end;
  const std::string word = "'" + std::string(line.substr(begin, end - begin)) + "'";
  const auto columns = [](int k) {
    return std::to_string(kFieldFirst[k]) + "-" + std::to_string(kFieldLast[k]);
  };
  for (int k = range.first; k <= range.last; ++k) {
    if (begin + 1 >= static_cast<std::size_t>(kFieldFirst[k]) &&
        begin < static_cast<std::size_t>(kFieldLast[k]))
      return Failure{slot, "fixed columns",
                     word + " (columns " + std::to_string(begin + 1) + "-" + std::to_string(end) +
                         ") runs past field " + std::to_string(k) + " (columns " + columns(k) +
                         ")",
                     column};
  }
  std::string fields;
  for (int k = range.first; k <= range.last; ++k)
    fields += (k > range.first ? ", " : "") + columns(k);
  return Failure{slot, "fixed columns",
                 word + " at column " + std::to_string(column) +
                     " lies outside the fixed MPS fields (columns " + fields + ")",
                 column};
}

/// Parses a whole field as a double (std::from_chars; a leading '+' is allowed): every
/// character must belong to the number, and a value out of the range of double is an error.
std::errc parseDouble(std::string_view s, double& value) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  if (s.empty()) return std::errc::invalid_argument;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc()) return ec;
  return ptr == s.data() + s.size() ? std::errc() : std::errc::invalid_argument;
}

bool isNumber(std::string_view s) {
  double v;
  return parseDouble(s, v) == std::errc();
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

/// Reads a numeric field; NaN and malformed text are failures, `finite` also rejects inf.
std::optional<Failure> readNumber(std::string_view text, int slot, const std::string& what,
                                  bool finite, double& value) {
  if (text.empty()) return Failure{slot, what, "missing value"};
  const std::errc ec = parseDouble(text, value);
  if (ec == std::errc::result_out_of_range)
    return Failure{slot, what,
                   "bad number '" + std::string(text) + "' (out of the range of double)"};
  if (ec != std::errc()) return Failure{slot, what, "bad number '" + std::string(text) + "'"};
  if (std::isnan(value)) return Failure{slot, what, "value is NaN"};
  if (finite && std::isinf(value)) return Failure{slot, what, "value is not finite"};
  return std::nullopt;
}

/// |v| >= 1e30 means infinity in RHS, RANGES and BOUNDS.
double mpsInfinity(double v) {
  if (v >= kMpsInfinity) return kInf;
  if (v <= -kMpsInfinity) return -kInf;
  return v;
}

/// Where a row name in COLUMNS/RHS/RANGES points.
struct RowRef {
  enum Kind { Objective, Dropped, Constraint } kind = Constraint;
  int index = -1;
};

/// One (row, value) pair of a COLUMNS, RHS or RANGES line.
struct Entry {
  RowRef row;
  double value = 0.0;
};

/// The meaning of a COLUMNS/RHS/RANGES line after reading it.
struct PairLine {
  std::string_view head;  ///< column name (COLUMNS) or set name (RHS, RANGES)
  int count = 0;
  std::array<Entry, 2> entries;
};

/// The meaning of a BOUNDS line.
struct BoundLine {
  std::string type;
  std::string_view set;
  int column = -1;
  double value = 0.0;
};

class MpsParser {
 public:
  explicit MpsParser(LineReader& in) : in_(in) {}
  Model parse();

 private:
  // ---- per line ----
  void handleLine(const std::string& line);
  void handleSectionHeader(std::string_view line);
  void handleDataLine(std::string_view line);
  [[noreturn]] void fail(const std::string& field, const std::string& message,
                         std::size_t column = 0) const {
    throw InputError(in_.sourceName(), in_.lineNumber(), static_cast<long>(column), field,
                     message);
  }
  [[noreturn]] void fail(const Failure& f) const { fail(f.field, f.message, f.column); }

  /// Tries the free split, then (for a line of fixed layout) the fixed columns of `range`;
  /// throws the more informative failure.
  template <class Result, class FreeToFields, class Interpret>
  Result readEitherWay(std::string_view line, FieldRange range, FreeToFields free_to_fields,
                       Interpret interpret);

  // ---- sections ----
  void readObjSense(std::string_view value);
  void readObjName(std::string_view value);
  void readRowsLine(std::string_view line);
  void readColumnsLine(std::string_view line);
  void readRhsOrRangesLine(std::string_view line, bool is_rhs);
  void readBoundsLine(std::string_view line);
  void readSosLine();
  void readIndicatorLine();

  std::optional<Failure> readRowsFields(const Fields& f, char& type, std::string_view& name) const;
  std::optional<Failure> readPairFields(const Fields& f, PairLine& out) const;
  std::optional<Failure> readBoundFields(const Fields& f, BoundLine& out) const;
  std::optional<Failure> resolveRow(std::string_view name, int slot, RowRef& ref) const;

  void applyColumnEntries(const PairLine& p);
  void applyRhs(const PairLine& p);
  void applyRanges(const PairLine& p);
  void applyBound(const BoundLine& b);
  void finishSos();
  bool setMatches(std::optional<std::string>& active, std::string_view set) const;

  // ---- at the end ----
  void finishRows();
  void finishColumns();
  void finishIndicators();

  LineReader& in_;
  Model model_;
  Section section_ = Section::None;
  bool ended_ = false;
  std::vector<std::string_view> tokens_;  // free split of the current line

  // Rows: type E/L/G, RHS, range, line of the last RHS/RANGES entry. One per row of a large
  // file, so the fields are ordered to fit in 32 bytes (with a std::optional range: 48).
  struct RowData {
    double rhs = 0.0;
    double range = 0.0;  // only if has_range
    long line = 0;
    char type = 'E';
    bool has_rhs = false;
    bool has_range = false;
  };
  std::vector<RowData> rows_;
  std::optional<std::string> wanted_objective_;  // from OBJNAME
  std::optional<std::string> objective_;
  bool objective_rhs_seen_ = false;
  NameIndex dropped_rows_;  // N rows other than the objective (their entries are ignored)

  // Columns.
  struct ColumnData {
    double lower = 0.0, upper = kInf;
    bool touched = false;    // any BOUNDS entry
    bool lower_set = false;  // an entry set the lower bound
    long line = 0;           // last BOUNDS line
  };
  std::vector<ColumnData> columns_;
  bool integer_block_ = false;
  int current_column_ = -1;
  bool current_has_cost_ = false;
  std::vector<int> row_last_column_;  // last column with an entry in each row (duplicate check)

  std::optional<std::string> rhs_set_, range_set_, bound_set_;

  // SOS set being read.
  struct PendingSos {
    SosType type;
    std::string name;
    int priority = 0;
    std::vector<int> columns;
    std::vector<double> weights;
    long line = 0;
  };
  std::optional<PendingSos> sos_;

  // INDICATORS lines: row, binary column, active value.
  struct PendingIndicator {
    int row;
    int binary;
    int value;
    long line;
  };
  std::vector<PendingIndicator> indicators_;
  std::unordered_set<std::string> sos_names_;
};

Model MpsParser::parse() {
  std::string line;
  while (!ended_ && in_.next(line)) {
    try {
      handleLine(line);
    } catch (const InputError& e) {
      if (!e.file().empty()) throw;
      fail(e.field(), e.message());  // an error raised by Model: add where it happened
    }
  }
  if (!ended_) fail("ENDATA", "file ends before ENDATA");
  finishRows();
  finishColumns();
  finishIndicators();
  return std::move(model_);
}

void MpsParser::handleLine(const std::string& line) {
  if (line.empty() || line[0] == '*') return;  // comment
  if (trim(line).empty()) return;              // blank line
  if (isBlank(line[0]))
    handleDataLine(line);
  else
    handleSectionHeader(line);
}

void MpsParser::handleSectionHeader(std::string_view line) {
  splitFree(line, tokens_);
  const std::string_view key = tokens_[0];
  const std::string_view rest = tokens_.size() > 1 ? tokens_[1] : std::string_view{};
  if (section_ == Section::Sos) finishSos();
  if (key == "NAME") {
    section_ = Section::Name;
    model_.setName(std::string(rest));
  } else if (key == "OBJSENSE") {
    section_ = Section::ObjSense;
    if (!rest.empty()) readObjSense(rest);
  } else if (key == "OBJNAME") {
    section_ = Section::ObjName;
    if (!rest.empty()) readObjName(rest);
  } else if (key == "ROWS") {
    section_ = Section::Rows;
  } else if (key == "COLUMNS") {
    section_ = Section::Columns;
  } else if (key == "RHS") {
    section_ = Section::Rhs;
  } else if (key == "RANGES") {
    section_ = Section::Ranges;
  } else if (key == "BOUNDS") {
    section_ = Section::Bounds;
  } else if (key == "SOS") {
    section_ = Section::Sos;
  } else if (key == "INDICATORS") {
    section_ = Section::Indicators;
  } else if (key == "ENDATA") {
    ended_ = true;
  } else if (key == "QUADOBJ" || key == "QMATRIX" || key == "QSECTION") {
    fail("section", "quadratic objectives are not supported (" + std::string(key) + " section)");
  } else if (key == "QCMATRIX") {
    fail("section", "quadratic constraints are not supported (QCMATRIX section)");
  } else {
    fail("section", "unknown section '" + std::string(key) + "'");
  }
}

// Every section reads the free split first, so the line is split here, once; the readers below
// use tokens_ (and `line` itself for the fixed-column fallback).
void MpsParser::handleDataLine(std::string_view line) {
  splitFree(line, tokens_);
  switch (section_) {
    case Section::None:
    case Section::Name:
      fail("section", "data line outside any section");
    case Section::ObjSense:
      return readObjSense(tokens_[0]);
    case Section::ObjName:
      return readObjName(tokens_[0]);
    case Section::Rows:
      return readRowsLine(line);
    case Section::Columns:
      return readColumnsLine(line);
    case Section::Rhs:
      return readRhsOrRangesLine(line, true);
    case Section::Ranges:
      return readRhsOrRangesLine(line, false);
    case Section::Bounds:
      return readBoundsLine(line);
    case Section::Sos:
      return readSosLine();
    case Section::Indicators:
      return readIndicatorLine();
  }
}

// The free split (tokens_) is tried first; `free_to_fields` places its tokens into the
// positional fields (or reports a wrong count). If the free reading fails and the fixed columns
// show the layout only fixed MPS has (isFixedLayout), they are read instead; a nonblank
// character outside the fields is a failure at the field after it. When both readings fail, the
// one that got further into the line is reported (the free one on a tie).
template <class Result, class FreeToFields, class Interpret>
Result MpsParser::readEitherWay(std::string_view line, FieldRange range,
                                FreeToFields free_to_fields, Interpret interpret) {
  Result result{};
  Fields f{};
  std::optional<Failure> free_failure = free_to_fields(tokens_, f);
  if (!free_failure) free_failure = interpret(f, result);
  if (!free_failure) return result;
  const FixedSplit fixed = splitFixed(line, range);
  if (!isFixedLayout(fixed.fields, range)) fail(*free_failure);
  result = Result{};
  std::optional<Failure> fixed_failure = interpret(fixed.fields, result);
  if (fixed.stray > 0) {
    int after = range.first;  // the first field that starts after the stray character
    while (after <= range.last && kFieldFirst[after] < static_cast<int>(fixed.stray)) ++after;
    if (!fixed_failure || fixed_failure->slot >= after)
      fixed_failure = strayFailure(line, fixed.stray, range, after);
  }
  if (!fixed_failure) return result;
  fail(fixed_failure->slot > free_failure->slot ? *fixed_failure : *free_failure);
}

void MpsParser::readObjSense(std::string_view value) {
  const std::string v = upper(value);
  if (v == "MAX" || v == "MAXIMIZE")
    model_.setSense(ObjectiveSense::Maximize);
  else if (v == "MIN" || v == "MINIMIZE")
    model_.setSense(ObjectiveSense::Minimize);
  else
    fail("OBJSENSE", "expected MAX, MAXIMIZE, MIN or MINIMIZE, got '" + std::string(value) + "'");
}

void MpsParser::readObjName(std::string_view value) {
  if (objective_) fail("OBJNAME", "OBJNAME must come before ROWS");
  wanted_objective_ = std::string(value);
}

// ---- ROWS: "type name" ------------------------------------------------------------------

std::optional<Failure> MpsParser::readRowsFields(const Fields& f, char& type,
                                                 std::string_view& name) const {
  const std::string t = upper(f[1]);
  if (t.size() != 1 || std::string_view("NELG").find(t[0]) == std::string_view::npos)
    return Failure{1, "row type",
                   "unknown row type '" + std::string(f[1]) + "' (expected N, E, L or G)"};
  if (f[2].empty()) return Failure{2, "row name", "missing row name"};
  type = t[0];
  name = f[2];
  return std::nullopt;
}

void MpsParser::readRowsLine(std::string_view line) {
  struct RowLine {
    char type;
    std::string_view name;
  };
  auto free_to_fields = [](const std::vector<std::string_view>& t,
                           Fields& f) -> std::optional<Failure> {
    if (t.size() != 2)
      return Failure{kCountSlot, "row",
                     "expected 2 fields (type, name), got " + std::to_string(t.size())};
    f[1] = t[0];
    f[2] = t[1];
    return std::nullopt;
  };
  auto interpret = [this](const Fields& f, RowLine& r) {
    return readRowsFields(f, r.type, r.name);
  };
  const RowLine r = readEitherWay<RowLine>(line, {1, 2}, free_to_fields, interpret);

  std::string name(r.name);
  if (model_.findRow(name) || dropped_rows_.contains(name) || (objective_ && *objective_ == name))
    fail("row name", "duplicate row name '" + name + "'");
  if (r.type == 'N') {
    const bool is_objective = wanted_objective_ ? name == *wanted_objective_ : !objective_;
    if (is_objective)
      objective_ = std::move(name);
    else
      dropped_rows_.add(name);  // later N rows carry no constraint: dropped
    return;
  }
  model_.addRow(std::move(name), -kInf, kInf);
  rows_.push_back(RowData{0.0, 0.0, in_.lineNumber(), r.type, false, false});
  row_last_column_.push_back(-1);
}

// ---- COLUMNS, RHS, RANGES: "head row value [row value]" ------------------------------------

std::optional<Failure> MpsParser::resolveRow(std::string_view name, int slot, RowRef& ref) const {
  // `name` points into the current line; the lookups take it as it is (no std::string copy).
  if (name.empty()) return Failure{slot, "row name", "missing row name"};
  if (objective_ && name == *objective_) {
    ref = {RowRef::Objective, -1};
  } else if (auto i = model_.findRow(name)) {
    ref = {RowRef::Constraint, *i};
  } else if (dropped_rows_.contains(name)) {
    ref = {RowRef::Dropped, -1};
  } else {
    return Failure{slot, "row name", "unknown row '" + std::string(name) + "'"};
  }
  return std::nullopt;
}

// Fields 2 = head (column or set name), 3 = row, 4 = value, 5 = row, 6 = value.
std::optional<Failure> MpsParser::readPairFields(const Fields& f, PairLine& out) const {
  out.head = f[2];
  out.count = 0;
  for (int k = 3; k <= 5; k += 2) {
    if (k == 5 && f[5].empty() && f[6].empty()) break;
    Entry& e = out.entries[out.count];
    if (auto bad = resolveRow(f[k], k, e.row)) return bad;
    if (auto bad = readNumber(f[k + 1], k + 1, "value", section_ == Section::Columns, e.value))
      return bad;
    ++out.count;
  }
  return std::nullopt;
}

void MpsParser::readColumnsLine(std::string_view line) {
  // Marker line: "name 'MARKER' 'INTORG'" or "name 'MARKER' 'INTEND'".
  if (tokens_.size() >= 2 && tokens_[1] == "'MARKER'") {
    const std::string_view kind = tokens_.size() >= 3 ? tokens_[2] : std::string_view{};
    if (kind == "'INTORG'")
      integer_block_ = true;
    else if (kind == "'INTEND'")
      integer_block_ = false;
    else
      fail("marker", "expected 'INTORG' or 'INTEND', got '" + std::string(kind) + "'");
    return;
  }
  auto free_to_fields = [](const std::vector<std::string_view>& t,
                           Fields& f) -> std::optional<Failure> {
    if (t.size() != 3 && t.size() != 5)
      return Failure{
          kCountSlot, "fields",
          "expected 3 or 5 fields (column row value [row value]), got " + std::to_string(t.size())};
    for (std::size_t k = 0; k < t.size(); ++k) f[k + 2] = t[k];
    return std::nullopt;
  };
  auto interpret = [this](const Fields& f, PairLine& p) -> std::optional<Failure> {
    if (f[2].empty()) return Failure{2, "column name", "missing column name"};
    return readPairFields(f, p);
  };
  applyColumnEntries(readEitherWay<PairLine>(line, {2, 6}, free_to_fields, interpret));
}

// A column's lines follow each other, so most lines continue the current column: that case
// compares the name with the current column's and needs no lookup.
void MpsParser::applyColumnEntries(const PairLine& p) {
  if (current_column_ < 0 || model_.columnNames()[current_column_] != p.head) {
    if (model_.findColumn(p.head))
      fail("column name", "duplicate column name '" + std::string(p.head) +
                              "' (a column's entries must be contiguous)");
    current_column_ = model_.addColumn(std::string(p.head), 0.0, kInf, 0.0,
                                       integer_block_ ? VarType::Integer : VarType::Continuous);
    columns_.emplace_back();
    current_has_cost_ = false;
  }
  const std::string& name = model_.columnNames()[current_column_];  // == p.head
  for (int k = 0; k < p.count; ++k) {
    const Entry& e = p.entries[k];
    if (e.row.kind == RowRef::Dropped) continue;
    if (e.row.kind == RowRef::Objective) {
      if (current_has_cost_) fail("row name", "duplicate objective entry in column '" + name + "'");
      current_has_cost_ = true;
      model_.setCost(current_column_, e.value);
      continue;
    }
    int& last = row_last_column_[e.row.index];
    if (last == current_column_)
      fail("row name", "duplicate entry for row '" + model_.rowNames()[e.row.index] +
                           "' in column '" + name + "'");
    last = current_column_;
    model_.addCoefficient(e.row.index, current_column_, e.value);
  }
}

// Free RHS/RANGES lines: "set row value [row value]", or without the set name
// "row value [row value]" (told apart by the second token being a number and the count).
void MpsParser::readRhsOrRangesLine(std::string_view line, bool is_rhs) {
  auto free_to_fields = [](const std::vector<std::string_view>& t,
                           Fields& f) -> std::optional<Failure> {
    if (t.size() < 2 || t.size() > 5)
      return Failure{
          kCountSlot, "fields",
          "expected 2 to 5 fields ([set] row value [row value]), got " + std::to_string(t.size())};
    // Without a set name at most 4 tokens fit (row value row value).
    const bool no_set = t.size() <= 4 && isNumber(t[1]) && (t.size() % 2 == 0 || !isNumber(t[2]));
    const std::size_t first = no_set ? 3 : 2;
    for (std::size_t k = 0; k < t.size(); ++k) f[k + first] = t[k];
    return std::nullopt;
  };
  auto interpret = [this](const Fields& f, PairLine& p) { return readPairFields(f, p); };
  const PairLine p = readEitherWay<PairLine>(line, {2, 6}, free_to_fields, interpret);
  if (is_rhs)
    applyRhs(p);
  else
    applyRanges(p);
}

// Only the first set is used: the first nonblank set name fixes it and lines naming another set
// are ignored. A line with a blank set name (fixed MPS allows it) belongs to any set.
bool MpsParser::setMatches(std::optional<std::string>& active, std::string_view set) const {
  if (set.empty()) return true;
  if (!active) active = std::string(set);
  return *active == set;
}
void MpsParser::applyRhs(const PairLine& p) {
  if (!setMatches(rhs_set_, p.head)) return;
  for (int k = 0; k < p.count; ++k) {
    const Entry& e = p.entries[k];
    if (e.row.kind == RowRef::Dropped) continue;
    if (e.row.kind == RowRef::Objective) {
      if (objective_rhs_seen_) fail("row name", "duplicate RHS entry for the objective row");
      objective_rhs_seen_ = true;
      if (!std::isfinite(e.value)) fail("value", "objective constant is not finite");
      model_.setObjectiveConstant(-e.value);  // RHS on the objective: constant -RHS
      continue;
    }
    RowData& r = rows_[e.row.index];
    if (r.has_rhs)
      fail("row name", "duplicate RHS entry for row '" + model_.rowNames()[e.row.index] + "'");
    r.has_rhs = true;
    r.rhs = mpsInfinity(e.value);
    r.line = in_.lineNumber();
  }
}

void MpsParser::applyRanges(const PairLine& p) {
  if (!setMatches(range_set_, p.head)) return;
  for (int k = 0; k < p.count; ++k) {
    const Entry& e = p.entries[k];
    if (e.row.kind != RowRef::Constraint) continue;  // a range on an N row means nothing
    RowData& r = rows_[e.row.index];
    if (r.has_range)
      fail("row name", "duplicate RANGES entry for row '" + model_.rowNames()[e.row.index] + "'");
    r.has_range = true;
    r.range = mpsInfinity(e.value);
    r.line = in_.lineNumber();
  }
}

// ---- BOUNDS: "type [set] column [value]" ----------------------------------------------------

bool boundNeedsValue(const std::string& type) {
  return type == "UP" || type == "LO" || type == "FX" || type == "LI" || type == "UI";
}
bool knownBoundType(const std::string& type) {
  return boundNeedsValue(type) || type == "FR" || type == "MI" || type == "PL" || type == "BV";
}

// Fields 1 = type, 2 = set, 3 = column, 4 = value.
std::optional<Failure> MpsParser::readBoundFields(const Fields& f, BoundLine& out) const {
  out.type = upper(f[1]);
  if (!knownBoundType(out.type))
    return Failure{1, "bound type", "unknown bound type '" + std::string(f[1]) + "'"};
  out.set = f[2];
  if (f[3].empty()) return Failure{3, "column name", "missing column name"};
  auto j = model_.findColumn(f[3]);
  if (!j) return Failure{3, "column name", "unknown column '" + std::string(f[3]) + "'"};
  out.column = *j;
  if (boundNeedsValue(out.type) || !f[4].empty()) {
    if (auto bad = readNumber(f[4], 4, "value", false, out.value)) return bad;
    out.value = mpsInfinity(out.value);
  }
  return std::nullopt;
}

void MpsParser::readBoundsLine(std::string_view line) {
  // Free form: "type set column value" or without set name "type column value"
  // (told apart by the count and by whether the last token is a number).
  auto free_to_fields = [](const std::vector<std::string_view>& t,
                           Fields& f) -> std::optional<Failure> {
    if (t.size() < 2 || t.size() > 4)
      return Failure{
          kCountSlot, "fields",
          "expected 2 to 4 fields (type [set] column [value]), got " + std::to_string(t.size())};
    f[1] = t[0];
    const bool needs_value = boundNeedsValue(upper(t[0]));
    const bool no_set = t.size() == 2 || (t.size() == 3 && needs_value && isNumber(t[2]));
    const std::size_t first = no_set ? 3 : 2;
    for (std::size_t k = 1; k < t.size(); ++k) f[k - 1 + first] = t[k];
    return std::nullopt;
  };
  auto interpret = [this](const Fields& f, BoundLine& b) { return readBoundFields(f, b); };
  const BoundLine b = readEitherWay<BoundLine>(line, {1, 4}, free_to_fields, interpret);
  if (setMatches(bound_set_, b.set)) applyBound(b);
}

// Bound rules: UP upper = v (and lower = -inf if v < 0 and the lower bound is still the default
// 0, as CPLEX and HiGHS do), LO lower = v, FX both = v, FR both infinite, MI lower = -inf,
// PL upper = +inf, BV binary, LI/UI integer with lower/upper = v.
void MpsParser::applyBound(const BoundLine& b) {
  ColumnData& c = columns_[b.column];
  c.touched = true;
  c.line = in_.lineNumber();
  const std::string& t = b.type;
  const double v = b.value;
  if (t == "UP" || t == "UI") {
    c.upper = v;
    if (v < 0 && c.lower == 0.0 && !c.lower_set) c.lower = -kInf;
  } else if (t == "LO" || t == "LI") {
    c.lower = v;
    c.lower_set = true;
  } else if (t == "FX") {
    c.lower = c.upper = v;
    c.lower_set = true;
  } else if (t == "FR") {
    c.lower = -kInf;
    c.upper = kInf;
    c.lower_set = true;
  } else if (t == "MI") {
    c.lower = -kInf;
    c.lower_set = true;
  } else if (t == "PL") {
    c.upper = kInf;
  } else if (t == "BV") {
    c.lower = 0.0;
    c.upper = 1.0;
    c.lower_set = true;
  }
  if (t == "BV" || t == "LI" || t == "UI") model_.setType(b.column, VarType::Integer);
}

// ---- SOS: "S1 SOS name [priority]" then "column weight" or "set column weight" -------------

void MpsParser::readSosLine() {
  const auto& t = tokens_;
  const std::string kind = upper(t[0]);
  if ((kind == "S1" || kind == "S2") && t.size() >= 2 && upper(t[1]) == "SOS") {
    finishSos();
    if (t.size() > 4) fail("SOS header", "expected 'S1|S2 SOS name [priority]'");
    PendingSos s{kind == "S1" ? SosType::One : SosType::Two, {}, 0, {}, {}, in_.lineNumber()};
    s.name = t.size() >= 3 ? std::string(t[2]) : "SOS" + std::to_string(model_.sosSets().size());
    if (!sos_names_.insert(s.name).second)
      fail("SOS name", "duplicate SOS set name '" + s.name + "'");
    if (t.size() == 4) {
      const auto [ptr, ec] = std::from_chars(t[3].data(), t[3].data() + t[3].size(), s.priority);
      if (ec != std::errc() || ptr != t[3].data() + t[3].size())
        fail("priority", "bad SOS priority '" + std::string(t[3]) + "'");
    }
    sos_ = std::move(s);
    return;
  }
  if (!sos_) fail("SOS header", "SOS member line before any 'S1 SOS' or 'S2 SOS' header");
  if (t.size() != 2 && t.size() != 3)
    fail("fields", "expected 'column weight' or 'set column weight', got " +
                       std::to_string(t.size()) + " fields");
  if (t.size() == 3 && t[0] != sos_->name)
    fail("SOS name",
         "member line names set '" + std::string(t[0]) + "' inside set '" + sos_->name + "'");
  const std::string column(t[t.size() - 2]);
  auto j = model_.findColumn(column);
  if (!j) fail("column name", "unknown column '" + column + "'");
  double w;
  if (auto bad = readNumber(t.back(), 0, "weight", true, w)) fail(*bad);
  if (std::find(sos_->columns.begin(), sos_->columns.end(), *j) != sos_->columns.end())
    fail("column name", "column '" + column + "' repeated in SOS set '" + sos_->name + "'");
  if (std::find(sos_->weights.begin(), sos_->weights.end(), w) != sos_->weights.end())
    fail("weight", "weight repeated in SOS set '" + sos_->name + "'");
  sos_->columns.push_back(*j);
  sos_->weights.push_back(w);
}

void MpsParser::finishSos() {
  if (!sos_) return;
  model_.addSos(sos_->type, sos_->name, std::move(sos_->columns), std::move(sos_->weights),
                sos_->priority);
  sos_.reset();
}

// ---- INDICATORS: "IF row column value" ------------------------------------------------------

void MpsParser::readIndicatorLine() {
  const auto& t = tokens_;
  if (t.size() != 4 || upper(t[0]) != "IF")
    fail("fields", "expected 'IF row column value', got " + std::to_string(t.size()) + " fields");
  const std::string row(t[1]), column(t[2]);
  const auto i = model_.findRow(row);
  if (!i) fail("row name", "unknown row '" + row + "' in INDICATORS");
  const auto j = model_.findColumn(column);
  if (!j) fail("column name", "unknown column '" + column + "' in INDICATORS");
  double v;
  if (auto bad = readNumber(t[3], 3, "value", true, v)) fail(*bad);
  if (v != 0.0 && v != 1.0) fail("value", "indicator value must be 0 or 1");
  for (const PendingIndicator& p : indicators_)
    if (p.row == *i) fail("row name", "row '" + row + "' named twice in INDICATORS");
  indicators_.push_back({*i, *j, static_cast<int>(v), in_.lineNumber()});
}

// The rows named in INDICATORS leave the linear rows and become indicator constraints: the
// model is rebuilt without them (columns, other rows, SOS sets unchanged).
void MpsParser::finishIndicators() {
  if (indicators_.empty()) return;
  std::vector<int> role(model_.numRows(), -1);
  for (std::size_t k = 0; k < indicators_.size(); ++k) role[indicators_[k].row] = static_cast<int>(k);
  const SparseMatrix rows = model_.matrix().transposed();
  Model out;
  out.setName(model_.name());
  out.setSense(model_.sense());
  out.setObjectiveName(model_.objectiveName());
  out.setObjectiveConstant(model_.objectiveConstant());
  for (int j = 0; j < model_.numColumns(); ++j)
    out.addColumn(model_.columnNames()[j], model_.colLower()[j], model_.colUpper()[j],
                  model_.cost()[j], model_.types()[j]);
  auto rowEntries = [&](int i, std::vector<int>& cols, std::vector<double>& vals) {
    cols.assign(rows.index.begin() + rows.start[i], rows.index.begin() + rows.start[i + 1]);
    vals.assign(rows.value.begin() + rows.start[i], rows.value.begin() + rows.start[i + 1]);
  };
  std::vector<int> cols;
  std::vector<double> vals;
  for (int i = 0; i < model_.numRows(); ++i) {
    if (role[i] >= 0) continue;
    rowEntries(i, cols, vals);
    out.addRow(model_.rowNames()[i], model_.rowLower()[i], model_.rowUpper()[i], cols, vals);
  }
  for (const SosSet& set : model_.sosSets())
    out.addSos(set.type, set.name, set.columns, set.weights, set.priority);
  for (const PendingIndicator& p : indicators_) {
    rowEntries(p.row, cols, vals);
    try {
      out.addIndicator(model_.rowNames()[p.row], p.binary, p.value, model_.rowLower()[p.row],
                       model_.rowUpper()[p.row], cols, vals);
    } catch (const InputError& e) {
      throw InputError(in_.sourceName(), p.line, "INDICATORS", e.what());
    }
  }
  model_ = std::move(out);
}

// ---- at the end -----------------------------------------------------------------------------

// Row bounds from type, RHS and range R: E [rhs, rhs] (R > 0: [rhs, rhs+|R|], R < 0:
// [rhs-|R|, rhs]), L [-inf, rhs] (range: [rhs-|R|, rhs]), G [rhs, +inf] (range: [rhs, rhs+|R|]).
void MpsParser::finishRows() {
  for (int i = 0; i < model_.numRows(); ++i) {
    const RowData& r = rows_[i];
    double lo = r.rhs, up = r.rhs;
    const double a = r.has_range ? std::fabs(r.range) : 0.0;
    if (r.type == 'L') lo = r.has_range ? r.rhs - a : -kInf;
    if (r.type == 'G') up = r.has_range ? r.rhs + a : kInf;
    if (r.type == 'E' && r.has_range && r.range > 0) up = r.rhs + a;
    if (r.type == 'E' && r.has_range && r.range < 0) lo = r.rhs - a;
    if (std::isnan(lo) || std::isnan(up) || lo == kInf || up == -kInf)
      throw InputError(in_.sourceName(), r.line, "row '" + model_.rowNames()[i] + "'",
                       "RHS/RANGES give no valid bounds");
    model_.setRowBounds(i, lo, up);
  }
}

// Integer columns never named in BOUNDS are binary; other bounds are checked here, after all of
// BOUNDS was read, and an error names the column's last BOUNDS line.
void MpsParser::finishColumns() {
  for (int j = 0; j < model_.numColumns(); ++j) {
    ColumnData& c = columns_[j];
    if (!c.touched && model_.types()[j] == VarType::Integer) c.upper = 1.0;
    const std::string field = "bounds of column '" + model_.columnNames()[j] + "'";
    if (c.lower > c.upper)
      throw InputError(in_.sourceName(), c.line, field,
                       "lower bound " + std::to_string(c.lower) + " exceeds upper bound " +
                           std::to_string(c.upper));
    if (c.lower == kInf || c.upper == -kInf)
      throw InputError(in_.sourceName(), c.line, field, "lower bound +inf or upper bound -inf");
    model_.setColumnBounds(j, c.lower, c.upper);
  }
  if (objective_) model_.setObjectiveName(*objective_);
}

}  // namespace

Model readMps(const std::string& path) {
  FileLineReader in(path);
  return MpsParser(in).parse();
}

Model readMpsString(const std::string& text, const std::string& source_name) {
  StringLineReader in(text, source_name);
  return MpsParser(in).parse();
}

}  // namespace discern::core
