#include "abstraction/csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace discern::abstraction {
namespace {


double parseNumber(const std::string& text, const core::LineReader& in, const std::string& column) {
  return parseCsvNumber(text, in.sourceName(), in.lineNumber(), column);
}

int findColumn(const std::vector<std::string>& header, const std::string& name,
               const core::LineReader& in) {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return static_cast<int>(c);
  throw core::InputError(in.sourceName(), in.lineNumber(), name, "column not found in the header");
}

}  // namespace

std::string trimCsvField(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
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
    throw core::InputError(source, line, column, "not a number: '" + text + "'");
  if (!std::isfinite(v))
    throw core::InputError(source, line, column, "value must be finite, got '" + text + "'");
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

SampleSet readSamplesCsv(const std::string& path, const CsvColumns& columns) {
  core::FileLineReader in(path);
  return readSamplesCsv(in, columns);
}

SampleSet readSamplesCsv(core::LineReader& in, const CsvColumns& columns) {
  if (columns.inputs.empty())
    throw core::InputError(in.sourceName(), 0, {}, "no input columns given");
  if (columns.output.empty())
    throw core::InputError(in.sourceName(), 0, {}, "no output column given");
  std::string line;
  std::vector<std::string> header;
  while (in.next(line)) {
    const std::string t = trimCsvField(line);
    if (t.empty() || t[0] == '#') continue;
    header = splitCsvLine(line, columns.delimiter);
    break;
  }
  if (header.empty()) throw core::InputError(in.sourceName(), in.lineNumber(), {}, "no header line");

  std::vector<int> in_cols;
  for (const auto& name : columns.inputs) in_cols.push_back(findColumn(header, name, in));
  const int out_col = findColumn(header, columns.output, in);
  const int eq_col = columns.eps_q_column.empty() ? -1 : findColumn(header, columns.eps_q_column, in);
  const int ep_col = columns.eps_p_column.empty() ? -1 : findColumn(header, columns.eps_p_column, in);

  SampleSet s(static_cast<int>(in_cols.size()));
  s.input_names = columns.inputs;
  s.output_name = columns.output;
  std::vector<double> q(in_cols.size());
  while (in.next(line)) {
    const std::string t = trimCsvField(line);
    if (t.empty() || t[0] == '#') continue;
    const auto fields = splitCsvLine(line, columns.delimiter);
    if (fields.size() != header.size())
      throw core::InputError(in.sourceName(), in.lineNumber(), {},
                             "expected " + std::to_string(header.size()) + " fields, found " +
                                 std::to_string(fields.size()));
    for (std::size_t k = 0; k < in_cols.size(); ++k)
      q[k] = parseNumber(fields[in_cols[k]], in, header[in_cols[k]]);
    const double p = parseNumber(fields[out_col], in, header[out_col]);
    const double eq = eq_col < 0 ? columns.eps_q : parseNumber(fields[eq_col], in, header[eq_col]);
    const double ep = ep_col < 0 ? columns.eps_p : parseNumber(fields[ep_col], in, header[ep_col]);
    if (eq < 0.0)
      throw core::InputError(in.sourceName(), in.lineNumber(), eq_col < 0 ? "eps_q" : header[eq_col],
                             "noise bound must be >= 0");
    if (ep < 0.0)
      throw core::InputError(in.sourceName(), in.lineNumber(), ep_col < 0 ? "eps_p" : header[ep_col],
                             "noise bound must be >= 0");
    s.add(q, p, eq, ep);
  }
  return s;
}

void writeSamplesCsv(const std::string& path, const SampleSet& samples) {
  std::ofstream out(path);
  if (!out) throw core::InputError(path, 0, {}, "cannot open for writing");
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (int k = 0; k < samples.dim(); ++k) {
    if (k < static_cast<int>(samples.input_names.size()))
      out << samples.input_names[k];
    else
      out << 'q' << k;
    out << ',';
  }
  out << (samples.output_name.empty() ? "p" : samples.output_name) << ",eps_q,eps_p\n";
  for (std::size_t j = 0; j < samples.size(); ++j) {
    for (int k = 0; k < samples.dim(); ++k) out << samples.q(j)[k] << ',';
    out << samples.p(j) << ',' << samples.epsQ(j) << ',' << samples.epsP(j) << '\n';
  }
  if (!out) throw core::InputError(path, 0, {}, "write failed");
}

}  // namespace discern::abstraction
