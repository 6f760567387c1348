/// \file mps_writer.cpp
/// Free-MPS writer. Layout written (one entry a line, fields separated by blanks):
///
///   NAME name
///   OBJSENSE / "    MAX"             only for maximisation
///   ROWS      " N  obj", then " E|L|G  row"
///   COLUMNS   "    col  row  value"; integer columns between MARKER INTORG / INTEND lines;
///             a column without any entry gets "col obj 0" so that it is not lost
///   RHS       "    RHS  row  value" for nonzero right-hand sides; on the objective row -c0
///   RANGES    "    RNG  row  value" for rows with two finite, different bounds
///   BOUNDS    "    BND" entries; see writeBounds for the rules
///   SOS       " S1 SOS name priority" then "    col weight"
///   INDICATORS " IF row col value": indicator constraints, written as rows (with the
///             indicators' names) after the linear rows, from a copy of the model that holds them
///   ENDATA
///
/// Numbers are printed with std::to_chars (shortest text that reads back to the same double).
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <unordered_set>

#include "core/error.hpp"
#include "core/mps.hpp"

namespace discern::core {
namespace {

/// Free MPS uses 1e30 for infinity where a value must be written (free rows).
constexpr double kMpsInfinity = 1e30;

std::string number(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

/// Makes a list of names writable in free MPS: blanks become '_' and an empty name gets
/// `prefix` + index; a name that then collides with one already taken gets "~k" appended.
std::vector<std::string> safeNames(const std::vector<std::string>& names, const char* prefix,
                                   std::unordered_set<std::string>& taken) {
  std::vector<std::string> out(names.size());
  // Names that need no change keep priority, so that they never get a suffix.
  std::vector<bool> changed(names.size(), false);
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::string s = names[i];
    for (char& c : s)
      if (std::isspace(static_cast<unsigned char>(c))) c = '_';
    if (s.empty()) s = prefix + std::to_string(i);
    changed[i] = s != names[i];
    out[i] = std::move(s);
    if (!changed[i]) taken.insert(out[i]);
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!changed[i]) continue;
    std::string s = out[i];
    for (int k = 1; taken.count(s); ++k) s = out[i] + "~" + std::to_string(k);
    taken.insert(s);
    out[i] = std::move(s);
  }
  return out;
}

/// How a row with lower < upper, both finite, is written: type 'G' (rhs = lower) or 'L'
/// (rhs = upper) with range R = upper - lower. The reader computes lower + R (G) or upper - R (L);
/// the form that gives back the other bound exactly is chosen. For some pairs neither does (R is
/// rounded and no double R reproduces it, e.g. lower = -8582235045.635724, upper =
/// 971504344.1930748); then the closer one is used, off by at most one unit in the last place
/// of the larger magnitude.
struct RangedRow {
  char type;
  double rhs;
  double range;
};
RangedRow rangedRow(double lower, double upper) {
  const double r = upper - lower;
  const double g_error = std::fabs((lower + r) - upper);
  const double l_error = std::fabs((upper - r) - lower);
  if (g_error <= l_error) return {'G', lower, r};
  return {'L', upper, r};
}

class MpsWriter {
 public:
  explicit MpsWriter(const Model& m, int first_indicator_row = -1)
      : m_(m), first_indicator_row_(first_indicator_row) {}
  std::string write();

 private:
  void line(std::initializer_list<std::string_view> fields);
  void writeRows();
  void writeColumns();
  void writeRhsAndRanges();
  void writeBounds();
  void writeSos();
  void writeIndicators();

  const Model& m_;
  int first_indicator_row_;  ///< rows from here on are the indicators' rows (-1: none)
  std::string out_;
  std::vector<std::string> row_names_, col_names_;
  std::string objective_;
};

/// One data line: four blanks, then the fields separated by two blanks.
void MpsWriter::line(std::initializer_list<std::string_view> fields) {
  out_ += "   ";
  for (std::string_view f : fields) {
    out_ += ' ';
    out_ += f;
    out_ += ' ';
  }
  out_.back() = '\n';
}

std::string MpsWriter::write() {
  std::unordered_set<std::string> row_taken, col_taken;
  std::vector<std::string> rows = m_.rowNames();
  if (first_indicator_row_ >= 0)
    for (std::size_t k = 0; k < m_.indicators().size(); ++k)
      rows[first_indicator_row_ + k] = m_.indicators()[k].name;
  row_names_ = safeNames(rows, "R", row_taken);
  col_names_ = safeNames(m_.columnNames(), "C", col_taken);
  // The objective shares the row namespace: it gets a suffix if a constraint has its name.
  std::unordered_set<std::string> none;
  const std::string objective = safeNames({m_.objectiveName()}, "obj", none)[0];
  objective_ = objective;
  for (int k = 1; row_taken.count(objective_); ++k)
    objective_ = objective + "~" + std::to_string(k);

  std::string name = m_.name();
  for (char& c : name)
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  out_ += name.empty() ? "NAME\n" : "NAME          " + name + "\n";
  if (m_.sense() == ObjectiveSense::Maximize) out_ += "OBJSENSE\n    MAX\n";
  writeRows();
  writeColumns();
  writeRhsAndRanges();
  writeBounds();
  writeSos();
  writeIndicators();
  out_ += "ENDATA\n";
  return std::move(out_);
}

void MpsWriter::writeRows() {
  out_ += "ROWS\n N  " + objective_ + "\n";
  for (int i = 0; i < m_.numRows(); ++i) {
    const double lo = m_.rowLower()[i], up = m_.rowUpper()[i];
    char type = 'E';
    if (lo == -kInf)
      type = 'L';  // also a free row: L with RHS 1e30
    else if (up == kInf)
      type = 'G';
    else if (lo != up)
      type = rangedRow(lo, up).type;
    out_ += ' ';
    out_ += type;
    out_ += "  " + row_names_[i] + "\n";
  }
}

void MpsWriter::writeColumns() {
  out_ += "COLUMNS\n";
  const SparseMatrix& a = m_.matrix();
  bool in_block = false;
  for (int j = 0; j < m_.numColumns(); ++j) {
    const bool integer = m_.types()[j] == VarType::Integer;
    if (integer != in_block) {
      line({"MARKER", "'MARKER'", integer ? "'INTORG'" : "'INTEND'"});
      in_block = integer;
    }
    const std::string& col = col_names_[j];
    const double c = m_.cost()[j];
    if (c != 0.0 || a.columnLength(j) == 0) line({col, objective_, number(c)});
    for (int k = a.start[j]; k < a.start[j + 1]; ++k)
      line({col, row_names_[a.index[k]], number(a.value[k])});
  }
  if (in_block) line({"MARKER", "'MARKER'", "'INTEND'"});
}

void MpsWriter::writeRhsAndRanges() {
  out_ += "RHS\n";
  if (m_.objectiveConstant() != 0.0) line({"RHS", objective_, number(-m_.objectiveConstant())});
  std::string ranges;
  for (int i = 0; i < m_.numRows(); ++i) {
    const double lo = m_.rowLower()[i], up = m_.rowUpper()[i];
    double rhs = 0.0;
    if (lo == -kInf && up == kInf)
      rhs = kMpsInfinity;
    else if (lo == -kInf)
      rhs = up;
    else if (up == kInf || lo == up)
      rhs = lo;
    else {
      const RangedRow r = rangedRow(lo, up);
      rhs = r.rhs;
      ranges += "    RNG  " + row_names_[i] + "  " + number(r.range) + "\n";
    }
    if (rhs != 0.0) line({"RHS", row_names_[i], number(rhs)});
  }
  if (!ranges.empty()) out_ += "RANGES\n" + ranges;
}

// Bounds (default [0, +inf] for continuous columns; integer columns always get an entry, since an
// integer column without one reads as binary): BV for integer [0,1]; FR for (-inf, +inf);
// FX for lower = upper; MI for lower -inf, LO for another finite lower; PL for integer [0, +inf];
// UP for a finite upper bound.
void MpsWriter::writeBounds() {
  std::string b;
  auto entry = [&](const char* type, const std::string& col, const std::string* value) {
    b += std::string(" ") + type + " BND  " + col;
    if (value) b += "  " + *value;
    b += '\n';
  };
  for (int j = 0; j < m_.numColumns(); ++j) {
    const double lo = m_.colLower()[j], up = m_.colUpper()[j];
    const bool integer = m_.types()[j] == VarType::Integer;
    const std::string& col = col_names_[j];
    if (integer && lo == 0.0 && up == 1.0) {
      entry("BV", col, nullptr);
    } else if (lo == -kInf && up == kInf) {
      entry("FR", col, nullptr);
    } else if (lo == up) {
      const std::string v = number(lo);
      entry("FX", col, &v);
    } else {
      if (lo == -kInf) entry("MI", col, nullptr);
      if (lo != -kInf && lo != 0.0) {
        const std::string v = number(lo);
        entry("LO", col, &v);
      }
      if (up != kInf) {
        const std::string v = number(up);
        entry("UP", col, &v);
      } else if (integer && lo == 0.0) {
        entry("PL", col, nullptr);
      }
    }
  }
  if (!b.empty()) out_ += "BOUNDS\n" + b;
}

void MpsWriter::writeSos() {
  if (m_.sosSets().empty()) return;
  out_ += "SOS\n";
  std::vector<std::string> names;
  for (const SosSet& s : m_.sosSets()) names.push_back(s.name);
  std::unordered_set<std::string> taken;
  names = safeNames(names, "SOS", taken);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const SosSet& s = m_.sosSets()[k];
    out_ += (s.type == SosType::One ? " S1 SOS  " : " S2 SOS  ") + names[k] + "  " +
            std::to_string(s.priority) + "\n";
    for (std::size_t i = 0; i < s.columns.size(); ++i)
      line({col_names_[s.columns[i]], number(s.weights[i])});
  }
}

void MpsWriter::writeIndicators() {
  if (first_indicator_row_ < 0) return;
  out_ += "INDICATORS\n";
  const auto& ind = m_.indicators();
  for (std::size_t k = 0; k < ind.size(); ++k)
    out_ += " IF  " + row_names_[first_indicator_row_ + k] + "  " + col_names_[ind[k].binary] +
            "  " + std::to_string(ind[k].active_value) + "\n";
}

bool endsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Writes `text` to the open descriptor `fd` (gzip'd if asked); false on any failure.
bool writeAll(int fd, const std::string& text, bool gzip) {
  if (gzip) {
    gzFile g = gzdopen(fd, "wb");
    if (g == nullptr) return false;
    bool ok = true;
    for (std::size_t pos = 0; ok && pos < text.size(); pos += 1 << 20) {
      const unsigned n = static_cast<unsigned>(std::min<std::size_t>(1 << 20, text.size() - pos));
      ok = gzwrite(g, text.data() + pos, n) == static_cast<int>(n);
    }
    return gzclose(g) == Z_OK && ok;  // gzclose closes fd
  }
  bool ok = true;
  for (std::size_t pos = 0; ok && pos < text.size();) {
    const ssize_t n = ::write(fd, text.data() + pos, text.size() - pos);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) pos += static_cast<std::size_t>(n);
  }
  return (::close(fd) == 0) && ok;
}

}  // namespace

std::string writeMpsString(const Model& model) {
  if (model.indicators().empty()) return MpsWriter(model).write();
  // The indicators' rows join a copy of the model as ordinary rows; the writer names them
  // after the indicators.
  Model copy = model;
  const int first = copy.numRows();
  for (const IndicatorConstraint& c : model.indicators())
    copy.addRow("~indicator" + std::to_string(copy.numRows()), c.lower, c.upper, c.columns,
                c.values);
  return MpsWriter(copy, first).write();
}

// The text goes to a temporary file in the target's folder (mkstemp), which is renamed onto the
// target only when complete: a failure leaves no partial file.
void writeMps(const Model& model, const std::string& path) {
  const std::string text = writeMpsString(model);
  std::string temp = path + ".tmpXXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0)
    throw InputError(path, 0, "file", std::string("cannot create file: ") + std::strerror(errno));
  ::fchmod(fd, 0644);  // mkstemp creates the file readable by its owner only
  if (!writeAll(fd, text, endsWith(path, ".gz"))) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw InputError(path, 0, "file", std::string("cannot write file: ") + std::strerror(err));
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw InputError(path, 0, "file",
                     std::string("cannot rename temporary file: ") + std::strerror(err));
  }
}

}  // namespace discern::core
