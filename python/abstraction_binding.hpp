#pragma once
/// \file abstraction_binding.hpp
/// discern.Abstraction: a piecewise affine abstraction (abstraction/pwa_abstraction.hpp) with
/// its data-driven bounds (abstraction/data_driven_bounds.hpp), in the form the JSON of
/// `discern abstract -o` holds it (apps/abstraction_json.hpp). Made by discern.abstract, by
/// discern.load_abstraction, and by the intent pipeline for its functions f^x, f^y, f^c.
///
/// \code
///   PyAbstraction a = PyAbstraction::fromModel(apps::loadAbstractionJson("model.json"));
///   py::dict bounds = a.eval(points);   // f_lo_pwa, f_lo_d, f_up_d, f_up_pwa per point
/// \endcode
#include <memory>
#include <optional>
#include <string>

#include <pybind11/pybind11.h>

#include "abstraction/abstraction_builder.hpp"
#include "apps/abstraction_json.hpp"

namespace discern::python {

namespace py = pybind11;

struct PyAbstraction {
  apps::AbstractionModel model;  ///< the regions, the merged samples (scaled), the column names
  std::shared_ptr<const abstraction::DataDrivenBounds> bounds;  ///< f_lo_D, f_up_D of model.samples
  std::optional<abstraction::SoundnessReport> soundness;        ///< of a build (none when loaded)
  py::object build = py::none();  ///< a build's sizes and stage times

  /// A loaded model: the bounds are recomputed from its samples (as `discern abstract eval`).
  static PyAbstraction fromModel(apps::AbstractionModel model);
  /// A built one, its bounds shared.
  static PyAbstraction fromBuild(const abstraction::Abstraction& built, const abstraction::CsvColumns& columns,
                                 const std::string& source);

  /// f_lo_pwa, f_lo_d, f_up_d, f_up_pwa at raw points (M x n), as `discern abstract eval`.
  py::dict eval(const py::handle& points) const;
};

}  // namespace discern::python
