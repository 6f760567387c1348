#pragma once
/// \file inclusion_model_binding.hpp
/// The model-set argument of discern.detect and discern.invalidate: a list of
/// discern.InclusionModel, or the path of a model file (docs/inclusion-model-json.md).
///
/// \code
///   std::vector<discrimination::InclusionModel> models = modelsArgument(args[0]);
/// \endcode
#include <vector>

#include <pybind11/pybind11.h>

#include "discrimination/inclusion_model.hpp"

namespace discern::python {

namespace py = pybind11;

/// A str or os.PathLike is read with apps::loadInclusionModelsJson (InputError naming the file
/// and the field); anything else is taken as a sequence of InclusionModel.
std::vector<discrimination::InclusionModel> modelsArgument(const py::handle& models_or_path);

}  // namespace discern::python
