#include "apps/intent/csv_rows.hpp"

#include <cmath>

#include "abstraction/csv.hpp"
#include "core/error.hpp"

namespace discern::apps::intent {
namespace {

bool blank(const std::string& s) { return abstraction::trimCsvField(s).empty(); }

}  // namespace

CsvRows::CsvRows(const std::string& path, char delimiter) : file_(path) {
  in_ = std::make_unique<core::FileLineReader>(path);
  std::string line;
  while (in_->next(line)) {
    if (blank(line)) continue;
    header_line_ = in_->lineNumber();
    if (delimiter != 0) {
      delimiter_ = delimiter;
    } else if (line.find(',') == std::string::npos &&
               line.find_first_of(" \t") != std::string::npos) {
      whitespace_ = true;
    }
    split(line, header_);
    return;
  }
  throw core::InputError(path, 0, {}, "empty file: no header line");
}

void CsvRows::split(const std::string& line, std::vector<std::string>& out) const {
  out.clear();
  if (whitespace_) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      out.push_back(line.substr(i, j - i));
      i = j;
    }
    return;
  }
  out = abstraction::splitCsvLine(line, delimiter_);
}

int CsvRows::findColumn(const std::string& name) const {
  for (std::size_t c = 0; c < header_.size(); ++c)
    if (header_[c] == name) return static_cast<int>(c);
  return -1;
}

int CsvRows::column(const std::string& name) const {
  const int c = findColumn(name);
  if (c < 0) throw core::InputError(file_, header_line_, name, "column not found in the header");
  return c;
}

long CsvRows::line() const { return in_->lineNumber(); }

bool CsvRows::next() {
  std::string line;
  while (in_->next(line)) {
    if (blank(line)) continue;
    split(line, fields_);
    if (fields_.size() < header_.size())
      throw core::InputError(file_, in_->lineNumber(), header_[fields_.size()],
                             "row has " + std::to_string(fields_.size()) + " fields, the header " +
                                 std::to_string(header_.size()));
    return true;
  }
  return false;
}

const std::string& CsvRows::text(int col) const { return fields_.at(static_cast<std::size_t>(col)); }

double CsvRows::number(int col) const {
  return abstraction::parseCsvNumber(text(col), file_, line(), header_[col]);
}

long CsvRows::integer(int col) const {
  const double v = number(col);
  if (v != std::floor(v) || std::fabs(v) > 9.0e15)
    throw core::InputError(file_, line(), header_[col], "not an integer: '" + text(col) + "'");
  return static_cast<long>(v);
}

}  // namespace discern::apps::intent
