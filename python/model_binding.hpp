#pragma once
/// \file model_binding.hpp
/// The pieces of discern.Model the other bindings use: reading a model file (the rule of
/// `discern solve`), building one from numpy arrays, and a model-or-path argument.
///
/// \code
///   std::shared_ptr<const core::Model> model = modelArgument(args[0]);  // a Model or a path
///   core::Model m = readModelFile("afiro.mps.gz");                      // MPS, or CPLEX LP for .lp
/// \endcode
#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "core/model.hpp"

namespace discern::python {

namespace py = pybind11;

/// MPS (free or fixed, plain or gzip'd); CPLEX LP for names ending in .lp / .lp.gz. A missing
/// file or a folder is a core::InputError naming the path.
core::Model readModelFile(const std::string& path);

/// Model.from_arrays (model_binding.cpp documents the arguments).
core::Model modelFromArrays(const py::handle& c, const py::handle& a, const py::handle& row_lower,
                            const py::handle& row_upper, const py::handle& col_lower,
                            const py::handle& col_upper, const py::handle& integrality,
                            const std::string& sense, const py::handle& sos1, const py::handle& names);

/// os.fspath(path) as a string (str and pathlib.Path alike).
std::string pathOf(const py::handle& path);

/// A discern.Model, or a path read with readModelFile.
inline std::shared_ptr<const core::Model> modelArgument(const py::handle& model_or_path) {
  if (py::isinstance<core::Model>(model_or_path)) return model_or_path.cast<std::shared_ptr<core::Model>>();
  return std::make_shared<const core::Model>(readModelFile(pathOf(model_or_path)));
}

/// The constraint matrix as scipy.sparse.csc_matrix (scipy imported on first use).
py::object sparseMatrixOf(const core::Model& model);

}  // namespace discern::python
