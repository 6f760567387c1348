#pragma once
/// \file numpy_arrays.hpp
/// numpy arrays in and out: copies between numpy and std::vector / Eigen, with the argument's
/// name in every error (core::InputError, raised in Python as discern.InputError).
///
/// \code
///   std::vector<double> c = toVector(args["c"], "c");              // any 1-D array-like
///   Eigen::MatrixXd S = toMatrix(region["S"], "regions[0].S");      // 2-D (a 1-D is one row)
///   py::array_t<double> out = toArray(result.x);                   // a copy
/// \endcode
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace discern::python {

namespace py = pybind11;

/// A C-contiguous float64 numpy array of `obj` (a copy only when numpy needs one).
py::array_t<double, py::array::c_style | py::array::forcecast> asDoubleArray(const py::handle& obj,
                                                                              const std::string& field);

/// The entries of a 1-D array-like (a scalar counts as one entry). Throws core::InputError
/// naming `field` for more dimensions or a value numpy cannot read as a number.
std::vector<double> toVector(const py::handle& obj, const std::string& field);
/// The same, with exactly `size` entries; a scalar is repeated `size` times.
std::vector<double> toVector(const py::handle& obj, const std::string& field, std::size_t size);
/// Integers (indices, pieces): every entry must be a whole number.
std::vector<int> toIntVector(const py::handle& obj, const std::string& field);

/// A 2-D array-like as an Eigen matrix; a 1-D one of length k is a 1 x k matrix, a scalar 1 x 1.
Eigen::MatrixXd toMatrix(const py::handle& obj, const std::string& field);
/// Row-major rows of a 2-D array-like (1-D: one column per entry when `column_if_1d`, so that
/// q of shape (N,) means N samples of one input).
std::vector<double> toRowMajor(const py::handle& obj, const std::string& field, bool column_if_1d,
                               std::size_t& rows, std::size_t& cols);

py::array_t<double> toArray(std::span<const double> values);
py::array_t<double> toArray(const Eigen::VectorXd& values);
py::array_t<int> toIntArray(std::span<const int> values);
/// A rows x cols numpy array of row-major data.
py::array_t<double> toArray2d(const double* data, std::size_t rows, std::size_t cols);
py::array_t<double> toArray2d(const Eigen::MatrixXd& m);

/// Python's str of text that may hold bytes that are not UTF-8 (they become U+FFFD).
py::str toStr(const std::string& text);

}  // namespace discern::python
