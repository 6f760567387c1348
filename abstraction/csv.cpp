#include "abstraction/csv.hpp"

#include <fstream>
#include <iomanip>
#include <limits>

#include "core/csv_table.hpp"
#include "core/error.hpp"

namespace discern::abstraction {

SampleSet readSamplesCsv(const std::string& path, const CsvColumns& columns) {
  core::FileLineReader in(path);
  return readSamplesCsv(in, columns);
}

SampleSet readSamplesCsv(core::LineReader& in, const CsvColumns& columns) {
  if (columns.inputs.empty())
    throw core::InputError(in.sourceName(), 0, {}, "no input columns given");
  if (columns.output.empty())
    throw core::InputError(in.sourceName(), 0, {}, "no output column given");
  core::CsvOptions options;
  options.delimiter = columns.delimiter;
  core::CsvReader rows(in, options);
  std::vector<int> in_cols;
  for (const auto& name : columns.inputs) in_cols.push_back(rows.column(name));
  const int out_col = rows.column(columns.output);
  const int eq_col = columns.eps_q_column.empty() ? -1 : rows.column(columns.eps_q_column);
  const int ep_col = columns.eps_p_column.empty() ? -1 : rows.column(columns.eps_p_column);

  SampleSet s(static_cast<int>(in_cols.size()));
  s.input_names = columns.inputs;
  s.output_name = columns.output;
  std::vector<double> q(in_cols.size());
  while (rows.next()) {
    for (std::size_t k = 0; k < in_cols.size(); ++k) q[k] = rows.number(in_cols[k]);
    const double p = rows.number(out_col);
    const double eq = eq_col < 0 ? columns.eps_q : rows.number(eq_col);
    const double ep = ep_col < 0 ? columns.eps_p : rows.number(ep_col);
    if (eq < 0.0)
      throw core::InputError(rows.file(), rows.line(), eq_col < 0 ? "eps_q" : rows.header()[eq_col],
                             "noise bound must be >= 0");
    if (ep < 0.0)
      throw core::InputError(rows.file(), rows.line(), ep_col < 0 ? "eps_p" : rows.header()[ep_col],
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
