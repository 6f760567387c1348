#include "python/numpy_arrays.hpp"

#include <cmath>

#include "core/error.hpp"

namespace discern::python {

using namespace pybind11::literals;

py::array_t<double, py::array::c_style | py::array::forcecast> asDoubleArray(const py::handle& obj,
                                                                              const std::string& field) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  try {
    // numpy's own conversion: lists, tuples, arrays of any numeric dtype.
    py::object converted = py::module_::import("numpy").attr("asarray")(obj, "dtype"_a = "float64");
    return Array::ensure(converted);
  } catch (py::error_already_set& e) {
    throw core::InputError({}, 0, field, std::string("not an array of numbers: ") + e.what());
  }
}

std::vector<double> toVector(const py::handle& obj, const std::string& field) {
  const auto a = asDoubleArray(obj, field);
  if (a.ndim() > 1) {
    // A (k, 1) or (1, k) array is a vector too.
    if (a.ndim() != 2 || (a.shape(0) != 1 && a.shape(1) != 1))
      throw core::InputError({}, 0, field,
                             "expected a 1-D array, got " + std::to_string(a.ndim()) + " dimensions");
  }
  return std::vector<double>(a.data(), a.data() + a.size());
}

std::vector<double> toVector(const py::handle& obj, const std::string& field, std::size_t size) {
  const bool scalar = asDoubleArray(obj, field).ndim() == 0;
  std::vector<double> v = toVector(obj, field);
  if (scalar) v.assign(size, v[0]);
  if (v.size() != size)
    throw core::InputError({}, 0, field,
                           "expected " + std::to_string(size) + " entries, got " + std::to_string(v.size()));
  return v;
}

std::vector<int> toIntVector(const py::handle& obj, const std::string& field) {
  const std::vector<double> v = toVector(obj, field);
  std::vector<int> out;
  out.reserve(v.size());
  for (double x : v) {
    if (!std::isfinite(x) || x != std::floor(x) || std::abs(x) > 2e9)
      throw core::InputError({}, 0, field, "expected integers, got " + std::to_string(x));
    out.push_back(static_cast<int>(x));
  }
  return out;
}

std::vector<double> toRowMajor(const py::handle& obj, const std::string& field, bool column_if_1d,
                               std::size_t& rows, std::size_t& cols) {
  const auto a = asDoubleArray(obj, field);
  if (a.ndim() > 2) throw core::InputError({}, 0, field, "expected a 2-D array, got " + std::to_string(a.ndim()) + " dimensions");
  if (a.ndim() == 2) {
    rows = static_cast<std::size_t>(a.shape(0));
    cols = static_cast<std::size_t>(a.shape(1));
  } else if (a.ndim() == 1) {
    rows = column_if_1d ? static_cast<std::size_t>(a.shape(0)) : 1;
    cols = column_if_1d ? 1 : static_cast<std::size_t>(a.shape(0));
  } else {
    rows = cols = 1;
  }
  return std::vector<double>(a.data(), a.data() + a.size());
}

Eigen::MatrixXd toMatrix(const py::handle& obj, const std::string& field) {
  std::size_t rows = 0, cols = 0;
  const std::vector<double> v = toRowMajor(obj, field, false, rows, cols);
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j) m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v[i * cols + j];
  return m;
}

py::array_t<double> toArray(std::span<const double> values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<double> toArray(const Eigen::VectorXd& values) {
  return toArray(std::span<const double>(values.data(), static_cast<std::size_t>(values.size())));
}

py::array_t<int> toIntArray(std::span<const int> values) {
  py::array_t<int> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<double> toArray2d(const double* data, std::size_t rows, std::size_t cols) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
  std::copy(data, data + rows * cols, out.mutable_data());
  return out;
}

py::array_t<double> toArray2d(const Eigen::MatrixXd& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  double* p = out.mutable_data();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) *p++ = m(i, j);
  return out;
}

py::str toStr(const std::string& text) {
  PyObject* s = PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "replace");
  if (!s) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(s);
}

}  // namespace discern::python
