#include "core/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <set>

#include "core/error.hpp"

namespace discern::core {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// The UTF-8 encoding of U+FEFF, which some editors put before the first line.
constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

}  // namespace

std::string trimCsvField(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && isBlank(s[b])) ++b;
  while (e > b && isBlank(s[e - 1])) --e;
  std::string t = s.substr(b, e - b);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  return t;
}

double parseCsvNumber(const std::string& text, const std::string& source, long line,
                      const std::string& column) {
  double v = 0.0;
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec != std::errc() || ptr != e)
    throw InputError(source, line, column, "not a number: '" + text + "'");
  if (!std::isfinite(v))
    throw InputError(source, line, column, "value must be finite, got '" + text + "'");
  return v;
}

std::vector<std::string> splitCsvLine(const std::string& line, char delimiter) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t pos = line.find(delimiter, start);
    fields.push_back(trimCsvField(line.substr(start, pos == std::string::npos ? std::string::npos : pos - start)));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return fields;
}

CsvReader::CsvReader(const std::string& path, const CsvOptions& options)
    : owned_(std::make_unique<FileLineReader>(path)), in_(owned_.get()), options_(options) {
  readHeader();
}

CsvReader::CsvReader(LineReader& in, const CsvOptions& options) : in_(&in), options_(options) {
  readHeader();
}

bool CsvReader::skipped(const std::string& line) const {
  const std::string t = trimCsvField(line);
  return t.empty() || (options_.skip_comments && t[0] == '#');
}

void CsvReader::readHeader() {
  while (in_->next(line_)) {
    if (in_->lineNumber() == 1 && line_.compare(0, kByteOrderMark.size(), kByteOrderMark) == 0)
      line_.erase(0, kByteOrderMark.size());
    if (skipped(line_)) continue;
    header_line_ = in_->lineNumber();
    if (options_.delimiter == 0) {
      whitespace_ = line_.find(',') == std::string::npos && line_.find_first_of(" \t") != std::string::npos;
      options_.delimiter = ',';
    }
    split(line_, header_);
    std::set<std::string> seen;
    for (const std::string& name : header_)
      if (!seen.insert(name).second)
        throw InputError(file(), header_line_, name, "the header names this column twice");
    return;
  }
  throw InputError(file(), 0, {}, "no header line");
}

void CsvReader::split(const std::string& line, std::vector<std::string>& out) const {
  if (!whitespace_) {
    out = splitCsvLine(line, options_.delimiter);
    return;
  }
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !isBlank(line[j])) ++j;
    out.push_back(line.substr(i, j - i));
    i = j;
  }
}

int CsvReader::findColumn(const std::string& name) const {
  for (std::size_t c = 0; c < header_.size(); ++c)
    if (header_[c] == name) return static_cast<int>(c);
  return -1;
}

int CsvReader::column(const std::string& name) const {
  const int c = findColumn(name);
  if (c < 0) throw InputError(file(), header_line_, name, "column not found in the header");
  return c;
}

bool CsvReader::next() {
  while (in_->next(line_)) {
    if (skipped(line_)) continue;
    split(line_, fields_);
    const std::size_t got = fields_.size(), want = header_.size();
    if (got < want || (options_.exact_fields && got > want))
      throw InputError(file(), line(), got < want ? header_[got] : std::string(),
                       "row has " + std::to_string(got) + " fields, the header " + std::to_string(want));
    return true;
  }
  return false;
}

const std::string& CsvReader::text(int col) const { return fields_.at(static_cast<std::size_t>(col)); }

double CsvReader::number(int col) const { return parseCsvNumber(text(col), file(), line(), header_.at(col)); }

long CsvReader::integer(int col) const {
  const double v = number(col);
  if (v != std::floor(v) || std::fabs(v) > 9.0e15)
    throw InputError(file(), line(), header_[col], "not an integer: '" + text(col) + "'");
  return static_cast<long>(v);
}

}  // namespace discern::core
