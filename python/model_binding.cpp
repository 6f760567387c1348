// discern.Model (core::Model), discern.read_model and Model.from_arrays.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "apps/cli_options.hpp"
#include "core/error.hpp"
#include "core/lp_format_reader.hpp"
#include "core/model.hpp"
#include "core/mps.hpp"
#include "python/bindings.hpp"
#include "python/model_binding.hpp"
#include "python/numpy_arrays.hpp"

namespace discern::python {

using namespace pybind11::literals;

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The constraint matrix of from_arrays as rows: a scipy.sparse matrix (anything with tocsr())
/// or a dense 2-D array-like; None is a matrix without rows.
struct RowMatrix {
  std::size_t rows = 0, cols = 0;
  std::vector<int> start{0};  ///< row i holds entries start[i] .. start[i+1]-1
  std::vector<int> index;
  std::vector<double> value;
};

RowMatrix rowMatrixOf(const py::handle& a, std::size_t columns) {
  RowMatrix r;
  if (a.is_none()) {
    r.cols = columns;
    return r;
  }
  if (py::hasattr(a, "tocsr")) {
    py::object csr = a.attr("tocsr")();
    const auto shape = csr.attr("shape").cast<std::pair<std::size_t, std::size_t>>();
    r.rows = shape.first;
    r.cols = shape.second;
    r.start = toIntVector(csr.attr("indptr"), "A.indptr");
    r.index = toIntVector(csr.attr("indices"), "A.indices");
    r.value = toVector(csr.attr("data"), "A.data");
    return r;
  }
  const std::vector<double> dense = toRowMajor(a, "A", false, r.rows, r.cols);
  for (std::size_t i = 0; i < r.rows; ++i) {
    for (std::size_t j = 0; j < r.cols; ++j) {
      const double v = dense[i * r.cols + j];
      if (v == 0.0) continue;
      r.index.push_back(static_cast<int>(j));
      r.value.push_back(v);
    }
    r.start.push_back(static_cast<int>(r.index.size()));
  }
  return r;
}

/// Optional bounds: None is `fill` for every entry, a scalar is repeated.
std::vector<double> boundsOf(const py::handle& obj, const std::string& field, std::size_t size, double fill) {
  if (obj.is_none()) return std::vector<double>(size, fill);
  return toVector(obj, field, size);
}

core::ObjectiveSense senseOf(std::string sense) {
  for (char& ch : sense) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (sense == "min" || sense == "minimize") return core::ObjectiveSense::Minimize;
  if (sense == "max" || sense == "maximize") return core::ObjectiveSense::Maximize;
  throw core::InputError({}, 0, "sense", "expected 'min' or 'max', got '" + sense + "'");
}

/// Column and row names: None (x0, x1, ... and r0, r1, ...), a list of column names, or a dict
/// with "columns" and/or "rows".
void namesOf(const py::handle& names, std::size_t n, std::size_t m, std::vector<std::string>& columns,
             std::vector<std::string>& rows) {
  for (std::size_t j = 0; j < n; ++j) columns.push_back(fmt::format("x{}", j));
  for (std::size_t i = 0; i < m; ++i) rows.push_back(fmt::format("r{}", i));
  if (names.is_none()) return;
  auto take = [](const py::handle& list, std::vector<std::string>& out, const char* field) {
    const auto given = list.cast<std::vector<std::string>>();
    if (given.size() != out.size())
      throw core::InputError({}, 0, field,
                             "expected " + std::to_string(out.size()) + " names, got " + std::to_string(given.size()));
    out = given;
  };
  if (py::isinstance<py::dict>(names)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(names);
    if (d.contains("columns")) take(d["columns"], columns, "names['columns']");
    if (d.contains("rows")) take(d["rows"], rows, "names['rows']");
    return;
  }
  take(names, columns, "names");
}

/// SOS-1 sets: each a list of column indices (weights 1, 2, ...), a pair (columns, weights) or a
/// dict {"columns": ..., "weights": ..., "name": ...}.
void addSos1Sets(core::Model& model, const py::handle& sos1) {
  if (sos1.is_none()) return;
  int k = 0;
  for (const py::handle& set : sos1) {
    const std::string field = "sos1[" + std::to_string(k) + "]";
    std::string name = fmt::format("sos{}", k);
    std::vector<int> columns;
    std::vector<double> weights;
    if (py::isinstance<py::dict>(set)) {
      const py::dict d = py::reinterpret_borrow<py::dict>(set);
      if (!d.contains("columns")) throw core::InputError({}, 0, field, "missing 'columns'");
      columns = toIntVector(d["columns"], field + ".columns");
      if (d.contains("weights")) weights = toVector(d["weights"], field + ".weights");
      if (d.contains("name")) name = d["name"].cast<std::string>();
    } else if (py::isinstance<py::tuple>(set) && py::len(set) == 2 &&
               py::hasattr(py::reinterpret_borrow<py::tuple>(set)[0], "__len__")) {
      const py::tuple t = py::reinterpret_borrow<py::tuple>(set);
      columns = toIntVector(t[0], field + " columns");
      weights = toVector(t[1], field + " weights");
    } else {
      columns = toIntVector(set, field);
    }
    if (weights.empty())
      for (std::size_t q = 0; q < columns.size(); ++q) weights.push_back(static_cast<double>(q + 1));
    for (int j : columns)
      if (j < 0 || j >= model.numColumns())
        throw core::InputError({}, 0, field, "unknown column " + std::to_string(j));
    model.addSos(core::SosType::One, name, columns, weights);
    ++k;
  }
}

}  // namespace

core::Model modelFromArrays(const py::handle& c, const py::handle& a, const py::handle& row_lower,
                            const py::handle& row_upper, const py::handle& col_lower,
                            const py::handle& col_upper, const py::handle& integrality,
                            const std::string& sense, const py::handle& sos1, const py::handle& names) {
  const std::vector<double> cost = toVector(c, "c");
  const std::size_t n = cost.size();
  const RowMatrix rows = rowMatrixOf(a, n);
  if (rows.cols != n)
    throw core::InputError({}, 0, "A",
                           "has " + std::to_string(rows.cols) + " columns, c has " + std::to_string(n) + " entries");
  const std::size_t m = rows.rows;
  const std::vector<double> rl = boundsOf(row_lower, "row_lower", m, -core::kInf);
  const std::vector<double> ru = boundsOf(row_upper, "row_upper", m, core::kInf);
  const std::vector<double> cl = boundsOf(col_lower, "col_lower", n, 0.0);
  const std::vector<double> cu = boundsOf(col_upper, "col_upper", n, core::kInf);
  const std::vector<double> integer = boundsOf(integrality, "integrality", n, 0.0);
  std::vector<std::string> column_names, row_names;
  namesOf(names, n, m, column_names, row_names);

  core::Model model;
  model.setSense(senseOf(sense));
  for (std::size_t j = 0; j < n; ++j)
    model.addColumn(column_names[j], cl[j], cu[j], cost[j],
                    integer[j] != 0.0 ? core::VarType::Integer : core::VarType::Continuous);
  if (rows.start.size() != m + 1) throw core::InputError({}, 0, "A", "indptr does not match the number of rows");
  for (std::size_t i = 0; i < m; ++i) {
    const auto first = static_cast<std::size_t>(rows.start[i]), last = static_cast<std::size_t>(rows.start[i + 1]);
    if (first > last || last > rows.index.size()) throw core::InputError({}, 0, "A", "indptr is not increasing");
    std::vector<int> cols(rows.index.begin() + first, rows.index.begin() + last);
    std::vector<double> vals(rows.value.begin() + first, rows.value.begin() + last);
    for (std::size_t k = 0; k < cols.size(); ++k) {
      if (cols[k] < 0 || static_cast<std::size_t>(cols[k]) >= n)
        throw core::InputError({}, 0, "A", "column index " + std::to_string(cols[k]) + " out of range");
      if (!std::isfinite(vals[k]))
        throw core::InputError({}, 0, "A[" + std::to_string(i) + ", " + std::to_string(cols[k]) + "]", "value is not finite");
    }
    model.addRow(row_names[i], rl[i], ru[i], cols, vals);
  }
  addSos1Sets(model, sos1);
  return model;
}

core::Model readModelFile(const std::string& path) {
  apps::checkInputPath(path);
  // The rule of `discern solve`: CPLEX LP for names ending in .lp / .lp.gz, MPS otherwise.
  if (endsWith(path, ".lp") || endsWith(path, ".lp.gz")) return core::readLp(path);
  return core::readMps(path);
}

std::string pathOf(const py::handle& path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

void bindModel(py::module_& m) {
  py::class_<core::Model, std::shared_ptr<core::Model>> model(m, "Model", R"doc(
An LP or MILP:  min/max c^T x + c0  s.t.  row_lower <= A x <= row_upper,
col_lower <= x <= col_upper, integrality, SOS sets, indicator constraints.
Read one with discern.read_model(path) or build one with Model.from_arrays(...).)doc");
  model.def_static("from_arrays", &modelFromArrays, "c"_a, "A"_a, "row_lower"_a = py::none(),
                  "row_upper"_a = py::none(), "col_lower"_a = py::none(), "col_upper"_a = py::none(),
                  "integrality"_a = py::none(), "sense"_a = "min", "sos1"_a = py::none(), "names"_a = py::none(),
                  R"doc(The model min/max c^T x s.t. row_lower <= A x <= row_upper, col_lower <= x <= col_upper.

A is dense (any 2-D array-like) or scipy.sparse. None means: row bounds -inf / +inf, column
bounds 0 / +inf, no integers. A scalar bound applies to every entry. integrality: nonzero marks
an integer column. sense: "min" or "max". sos1: SOS-1 sets, each a list of columns (weights
1, 2, ...), a pair (columns, weights) or a dict {"columns", "weights", "name"}. names: a list
of column names, or a dict {"columns": [...], "rows": [...]}. Bad input raises InputError
naming the argument.)doc")
      .def_property_readonly("name", &core::Model::name)
      .def_property_readonly("sense", [](const core::Model& x) {
        return x.sense() == core::ObjectiveSense::Maximize ? "max" : "min";
      })
      .def_property_readonly("num_rows", &core::Model::numRows)
      .def_property_readonly("num_columns", &core::Model::numColumns)
      .def_property_readonly("num_nonzeros", [](const core::Model& x) { return x.matrix().nonzeros(); })
      .def_property_readonly("num_integers", &core::Model::numIntegers)
      .def_property_readonly("is_mip", &core::Model::isMip, "integer columns, SOS sets or indicators")
      .def_property_readonly("c", [](const core::Model& x) { return toArray(x.cost()); })
      .def_property_readonly("objective_constant", &core::Model::objectiveConstant)
      .def_property_readonly("col_lower", [](const core::Model& x) { return toArray(x.colLower()); })
      .def_property_readonly("col_upper", [](const core::Model& x) { return toArray(x.colUpper()); })
      .def_property_readonly("row_lower", [](const core::Model& x) { return toArray(x.rowLower()); })
      .def_property_readonly("row_upper", [](const core::Model& x) { return toArray(x.rowUpper()); })
      .def_property_readonly("integrality", [](const core::Model& x) {
        py::array_t<bool> out(x.numColumns());
        for (int j = 0; j < x.numColumns(); ++j) out.mutable_data()[j] = x.types()[j] == core::VarType::Integer;
        return out;
      })
      .def_property_readonly("column_names", &core::Model::columnNames)
      .def_property_readonly("row_names", &core::Model::rowNames)
      .def_property_readonly("sos", [](const core::Model& x) {
        py::list sets;
        for (const core::SosSet& s : x.sosSets())
          sets.append(py::dict("type"_a = static_cast<int>(s.type), "name"_a = s.name,
                               "columns"_a = toIntArray(s.columns), "weights"_a = toArray(s.weights)));
        return sets;
      }, "the SOS sets: dicts with type (1 or 2), name, columns, weights")
      .def_property_readonly("num_indicators", [](const core::Model& x) { return x.indicators().size(); })
      .def_property_readonly("A", &sparseMatrixOf, "the constraint matrix as a scipy.sparse.csc_matrix")
      .def("A_dense", [](const core::Model& x) {
        const core::SparseMatrix& a = x.matrix();
        std::vector<double> dense(static_cast<std::size_t>(a.rows) * a.cols, 0.0);
        for (int j = 0; j < a.cols; ++j)
          for (int k = a.start[j]; k < a.start[j + 1]; ++k) dense[static_cast<std::size_t>(a.index[k]) * a.cols + j] = a.value[k];
        return toArray2d(dense.data(), a.rows, a.cols);
      }, "the constraint matrix as a dense numpy array")
      .def("objective_value", [](const core::Model& x, const py::handle& point) {
        return x.objectiveValue(toVector(point, "x", static_cast<std::size_t>(x.numColumns())));
      }, "x"_a, "c^T x + c0")
      .def("write_mps", [](const core::Model& x, const py::handle& path) { core::writeMps(x, pathOf(path)); },
           "path"_a, "writes free MPS (gzip'd for a name ending in .gz)")
      .def("to_mps", &core::writeMpsString, "the free-MPS text")
      .def("__repr__", [](const core::Model& x) {
        return "<discern.Model '" + x.name() + "': " + std::to_string(x.numRows()) + " rows, " +
               std::to_string(x.numColumns()) + " columns (" + std::to_string(x.numIntegers()) + " integer), " +
               std::to_string(x.matrix().nonzeros()) + " nonzeros>";
      });

  m.def("read_model", [](const py::handle& path) { return readModelFile(pathOf(path)); }, "path"_a,
        R"doc(Reads an MPS file (free or fixed, plain or gzip'd) or, for a name ending in .lp or
.lp.gz, a CPLEX LP file. A malformed file raises InputError naming the file, the line and the field.)doc");
  m.def("read_model_string", [](const std::string& text, const std::string& format, const std::string& source) {
    if (format == "lp") return core::readLpString(text, source);
    if (format == "mps") return core::readMpsString(text, source);
    throw core::InputError({}, 0, "format", "expected 'mps' or 'lp', got '" + format + "'");
  }, "text"_a, "format"_a = "mps", "source"_a = "<string>", "Parses MPS (format='mps') or CPLEX LP (format='lp') text.");
}

py::object sparseMatrixOf(const core::Model& model) {
  const core::SparseMatrix& a = model.matrix();
  py::object csc = py::module_::import("scipy.sparse").attr("csc_matrix");
  return csc(py::make_tuple(toArray(a.value), toIntArray(a.index), toIntArray(a.start)),
             "shape"_a = py::make_tuple(a.rows, a.cols));
}

}  // namespace discern::python
