// discern.InclusionModel (discrimination/inclusion_model.hpp) from numpy arrays or from the JSON
// of docs/inclusion-model-json.md (apps/inclusion_model_json.hpp), and back.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/stl.h>

#include "apps/cli_options.hpp"
#include "apps/inclusion_model_json.hpp"
#include "core/error.hpp"
#include "discrimination/inclusion_model.hpp"
#include "python/bindings.hpp"
#include "python/inclusion_model_binding.hpp"
#include "python/model_binding.hpp"
#include "python/numpy_arrays.hpp"

namespace discern::python {

using namespace pybind11::literals;
namespace dd = discern::discrimination;

namespace {

/// A box: a pair (lo, hi) or a dict {"lo": ..., "hi": ...}.
dd::Box boxOf(const py::handle& obj, const std::string& field) {
  py::object lo, hi;
  if (py::isinstance<py::dict>(obj)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(obj);
    if (!d.contains("lo") || !d.contains("hi")) throw core::InputError({}, 0, field, "expected {'lo': ..., 'hi': ...}");
    lo = d["lo"];
    hi = d["hi"];
  } else {
    const auto pair = obj.cast<std::vector<py::object>>();
    if (pair.size() != 2) throw core::InputError({}, 0, field, "expected a pair (lo, hi)");
    lo = pair[0];
    hi = pair[1];
  }
  const std::vector<double> l = toVector(lo, field + ".lo"), h = toVector(hi, field + ".hi");
  dd::Box b;
  b.lo = Eigen::Map<const Eigen::VectorXd>(l.data(), static_cast<Eigen::Index>(l.size()));
  b.hi = Eigen::Map<const Eigen::VectorXd>(h.data(), static_cast<Eigen::Index>(h.size()));
  return b;
}

Eigen::VectorXd vectorOf(const py::handle& obj, const std::string& field) {
  const std::vector<double> v = toVector(obj, field);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

py::handle item(const py::dict& d, const char* key, const std::string& field) {
  if (!d.contains(key)) throw core::InputError({}, 0, field + "." + key, "missing field");
  return d[key];
}

/// The matrix or vector d[key], named field.key in errors.
Eigen::MatrixXd matrixField(const py::dict& d, const char* key, const std::string& field) {
  return toMatrix(item(d, key, field), field + "." + key);
}
Eigen::VectorXd vectorField(const py::dict& d, const char* key, const std::string& field) {
  return vectorOf(item(d, key, field), field + "." + key);
}

dd::StateRegion stateRegionOf(const py::handle& obj, const std::string& field) {
  const py::dict d = obj.cast<py::dict>();
  dd::StateRegion r;
  r.S = matrixField(d, "S", field);
  r.beta = vectorField(d, "beta", field);
  r.A_lo = matrixField(d, "A_lo", field);
  r.A_up = matrixField(d, "A_up", field);
  r.h_lo = vectorField(d, "h_lo", field);
  r.h_up = vectorField(d, "h_up", field);
  return r;
}

dd::ConstraintRegion constraintRegionOf(const py::handle& obj, const std::string& field) {
  const py::dict d = obj.cast<py::dict>();
  dd::ConstraintRegion r;
  r.G = matrixField(d, "G", field);
  r.g = vectorField(d, "g", field);
  r.B = matrixField(d, "B", field);
  r.b = vectorField(d, "b", field);
  return r;
}

std::vector<std::string> namesOr(const py::handle& given, const char* prefix, Eigen::Index count) {
  if (!given.is_none()) return given.cast<std::vector<std::string>>();
  std::vector<std::string> names;
  for (Eigen::Index k = 0; k < count; ++k) names.push_back(prefix + std::to_string(k));
  return names;
}

dd::InclusionModel makeModel(const std::string& name, const py::handle& C, const py::handle& W, const py::handle& V,
                             const py::handle& regions, const py::handle& constraint_regions,
                             const py::handle& states, const py::handle& outputs, const py::handle& state_bounds) {
  dd::InclusionModel m;
  m.name = name;
  m.C = toMatrix(C, "C");
  m.W = boxOf(W, "W");
  m.V = boxOf(V, "V");
  int k = 0;
  for (const py::handle& r : regions) m.regions.push_back(stateRegionOf(r, "regions[" + std::to_string(k++) + "]"));
  k = 0;
  for (const py::handle& r : constraint_regions)
    m.constraint_regions.push_back(constraintRegionOf(r, "constraint_regions[" + std::to_string(k++) + "]"));
  m.state_names = namesOr(states, "x", m.C.cols());
  m.output_names = namesOr(outputs, "y", m.C.rows());
  if (!state_bounds.is_none()) m.state_bounds = boxOf(state_bounds, "state_bounds");
  m.finalize();  // every size and value checked; InputError naming the model and the field
  return m;
}

py::dict boxDict(const dd::Box& b) { return py::dict("lo"_a = toArray(b.lo), "hi"_a = toArray(b.hi)); }

std::string jsonText(const py::handle& text_or_dict) {
  if (py::isinstance<py::str>(text_or_dict)) return text_or_dict.cast<std::string>();
  return py::module_::import("json").attr("dumps")(text_or_dict).cast<std::string>();
}

}  // namespace

std::vector<dd::InclusionModel> modelsArgument(const py::handle& models_or_path) {
  if (py::isinstance<py::str>(models_or_path) || py::hasattr(models_or_path, "__fspath__")) {
    const std::string path = pathOf(models_or_path);
    apps::checkInputPath(path);
    return apps::loadInclusionModelsJson(path);
  }
  return models_or_path.cast<std::vector<dd::InclusionModel>>();
}

void bindInclusionModel(py::module_& m) {
  py::class_<dd::InclusionModel>(m, "InclusionModel", R"doc(
A constrained piecewise affine inclusion model (paper eqs. (19)-(21), docs/inclusion-model-json.md):
state regions {x : S x <= beta} with A_lo x + h_lo + w_lo <= x+ <= A_up x + h_up + w_up, optional
constraint regions {x : G x <= g} with B x <= b, outputs y = C x + v, w in W, v in V.

    InclusionModel(name, C, W, V, regions, constraint_regions=(), states=None, outputs=None,
                   state_bounds=None)

W, V, state_bounds: a pair (lo, hi) or a dict {"lo", "hi"}; regions: dicts with S, beta, A_lo,
h_lo, A_up, h_up; constraint_regions: dicts with G, g, B, b. The model is checked (and its
domain computed) at once: bad input raises InputError naming the field.)doc")
      .def(py::init(&makeModel), "name"_a, "C"_a, "W"_a, "V"_a, "regions"_a,
           "constraint_regions"_a = py::tuple(), "states"_a = py::none(), "outputs"_a = py::none(),
           "state_bounds"_a = py::none())
      .def_readonly("name", &dd::InclusionModel::name)
      .def_readonly("states", &dd::InclusionModel::state_names)
      .def_readonly("outputs", &dd::InclusionModel::output_names)
      .def_property_readonly("C", [](const dd::InclusionModel& x) { return toArray2d(x.C); })
      .def_property_readonly("W", [](const dd::InclusionModel& x) { return boxDict(x.W); })
      .def_property_readonly("V", [](const dd::InclusionModel& x) { return boxDict(x.V); })
      .def_property_readonly("domain", [](const dd::InclusionModel& x) { return boxDict(x.domain); },
                             "the finite box holding every state (big-M constants, propagation)")
      .def_property_readonly("regions", [](const dd::InclusionModel& x) {
        py::list out;
        for (const dd::StateRegion& r : x.regions)
          out.append(py::dict("S"_a = toArray2d(r.S), "beta"_a = toArray(r.beta), "A_lo"_a = toArray2d(r.A_lo),
                              "h_lo"_a = toArray(r.h_lo), "A_up"_a = toArray2d(r.A_up), "h_up"_a = toArray(r.h_up)));
        return out;
      })
      .def_property_readonly("constraint_regions", [](const dd::InclusionModel& x) {
        py::list out;
        for (const dd::ConstraintRegion& r : x.constraint_regions)
          out.append(py::dict("G"_a = toArray2d(r.G), "g"_a = toArray(r.g), "B"_a = toArray2d(r.B), "b"_a = toArray(r.b)));
        return out;
      })
      .def("__repr__", [](const dd::InclusionModel& x) {
        return "<discern.InclusionModel '" + x.name + "': " + std::to_string(x.stateDim()) + " states, " +
               std::to_string(x.outputDim()) + " outputs, " + std::to_string(x.regions.size()) + " regions>";
      });

  m.def("load_inclusion_models", [](const py::handle& path) { return modelsArgument(path); }, "path"_a,
        "reads the model file of `discern detect` / `discern invalidate` (docs/inclusion-model-json.md)");
  m.def("inclusion_models_from_json", [](const py::handle& json, const std::string& source) {
    const std::string text = jsonText(json);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      throw core::InputError(source, 0, {}, std::string("JSON syntax error: ") + e.what());
    }
    return apps::inclusionModelsFromJson(j, source);
  }, "json"_a, "source"_a = "<string>", "the models of a JSON text or of the dict json.loads gives");
  m.def("inclusion_models_to_json", [](const std::vector<dd::InclusionModel>& models) {
    return apps::toJson(models).dump(1);
  }, "models"_a, "the JSON text of docs/inclusion-model-json.md");
  m.def("save_inclusion_models", [](const py::handle& path, const std::vector<dd::InclusionModel>& models) {
    apps::saveInclusionModelsJson(pathOf(path), models);
  }, "path"_a, "models"_a, "writes the model file (through a temporary file)");
}

}  // namespace discern::python
