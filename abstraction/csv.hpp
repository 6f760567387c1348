#pragma once
/// \file csv.hpp
/// Sample sets from and to CSV files (read with core/csv_table.hpp). The first line is a header;
/// input and output columns are chosen by name, and optional columns give per-point noise
/// bounds. Bad input throws core::InputError naming the file, the line and the column.
///
/// \code
///   CsvColumns cols;
///   cols.inputs = {"v_x", "a_x"};
///   cols.output = "f_c";
///   SampleSet s = readSamplesCsv("samples.csv", cols);
///   writeSamplesCsv("copy.csv", s);   // header: inputs..., output, eps_q, eps_p
/// \endcode
#include <string>
#include <vector>

#include "abstraction/sample_set.hpp"
#include "core/line_reader.hpp"

namespace discern::abstraction {

struct CsvColumns {
  std::vector<std::string> inputs;  ///< input column names, in the order of q
  std::string output;               ///< output column name
  std::string eps_q_column;         ///< optional per-point input noise column ("" = none)
  std::string eps_p_column;         ///< optional per-point output noise column ("" = none)
  double eps_q = 0.0;               ///< noise bound used when there is no eps_q column
  double eps_p = 0.0;               ///< noise bound used when there is no eps_p column
  char delimiter = ',';
};

/// Reads a (plain or gzip'd) CSV file. Blank lines and lines starting with '#' are skipped; every
/// row has as many fields as the header.
SampleSet readSamplesCsv(const std::string& path, const CsvColumns& columns);
/// Same, from any line source (its sourceName() appears in the errors).
SampleSet readSamplesCsv(core::LineReader& in, const CsvColumns& columns);

/// Writes inputs, output, eps_q, eps_p with full precision (round trip exact). Throws
/// core::InputError if the file cannot be written.
void writeSamplesCsv(const std::string& path, const SampleSet& samples);

}  // namespace discern::abstraction
