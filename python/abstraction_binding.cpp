// discern.abstract, discern.Abstraction and discern.load_abstraction: the pipeline of
// abstraction/abstraction_builder.hpp on numpy arrays, evaluated as `discern abstract eval`
// evaluates, saved and loaded in the JSON of `discern abstract -o` (apps/abstraction_json.hpp).
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "abstraction/abstraction_builder.hpp"
#include "apps/abstraction_json.hpp"
#include "apps/cli_options.hpp"
#include "core/error.hpp"
#include "python/abstraction_binding.hpp"
#include "python/bindings.hpp"
#include "python/model_binding.hpp"
#include "python/numpy_arrays.hpp"

namespace discern::python {

using namespace pybind11::literals;
namespace ab = discern::abstraction;

namespace {

/// The samples of abstract(): q (N x n, or N for one input), p (N), eps_q and eps_p (a scalar
/// for every sample or one per sample).
ab::SampleSet samplesOf(const py::handle& q, const py::handle& p, const py::handle& eps_q, const py::handle& eps_p,
                        const std::vector<std::string>& names, const std::string& output) {
  std::size_t rows = 0, n = 0;
  const std::vector<double> qs = toRowMajor(q, "q", true, rows, n);
  const std::vector<double> ps = toVector(p, "p", rows);
  const std::vector<double> eq = toVector(eps_q, "eps_q", rows);
  const std::vector<double> ep = toVector(eps_p, "eps_p", rows);
  ab::SampleSet s(static_cast<int>(n));
  s.reserve(rows);
  for (std::size_t j = 0; j < rows; ++j)
    s.add(std::span<const double>(qs.data() + j * n, n), ps[j], eq[j], ep[j]);
  s.input_names = names;
  s.output_name = output;
  return s;
}

std::vector<std::string> inputNames(const py::handle& given, std::size_t n) {
  std::vector<std::string> names;
  if (given.is_none()) {
    for (std::size_t k = 0; k < n; ++k) names.push_back(fmt::format("q{}", k));
    return names;
  }
  names = given.cast<std::vector<std::string>>();
  if (names.size() != n)
    throw core::InputError({}, 0, "input_names", "expected " + std::to_string(n) + " names, got " + std::to_string(names.size()));
  return names;
}

/// The builder's options from the keywords of abstract(), under the names of `discern abstract`.
ab::BuildOptions buildOptionsOf(const py::kwargs& kwargs, const std::string& norm, std::size_t n) {
  ab::BuildOptions o;
  o.norm = ab::parseNorm(norm);
  o.shift = ab::ShiftRule::Certified;  // the default of `discern abstract --shift`
  o.source = "discern.abstract";
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first).cast<std::string>();
    const py::handle v = item.second;
    if (key == "lipschitz") {
      if (!v.is_none()) o.lipschitz = toVector(v, key, 1)[0];
    } else if (key == "lipschitz_factor") {
      o.lipschitz_factor = toVector(v, key, 1)[0];
    } else if (key == "delta_q") {
      o.delta_q = toVector(v, key, 1)[0];
    } else if (key == "pieces") {
      o.pieces = toIntVector(v, key);
      if (o.pieces.size() == 1 && n > 1) o.pieces.assign(n, o.pieces[0]);
    } else if (key == "resolution") {
      o.resolution = toVector(v, key, 1)[0];
    } else if (key == "one_shot") {
      o.mode = v.cast<bool>() ? ab::AbstractionMode::OneShot : ab::AbstractionMode::Incremental;
    } else if (key == "scaling") {
      const std::string s = v.cast<std::string>();
      if (s != "data-range" && s != "raw" && s != "user")
        throw core::InputError({}, 0, key, "expected data-range, raw or user, got '" + s + "'");
      o.scaling = s == "raw" ? ab::ScalingMode::Raw : s == "user" ? ab::ScalingMode::User : ab::ScalingMode::DataRange;
    } else if (key == "scales") {
      o.scales = toVector(v, key);
    } else if (key == "input_noise") {
      o.input_noise = toVector(v, key, n);
    } else if (key == "min_points") {
      o.min_points = toIntVector(v, key).at(0);
    } else if (key == "margin") {
      o.margin = toVector(v, key, 1)[0];
    } else if (key == "bound_margin") {
      o.bound_margin = toVector(v, key, 1)[0];
    } else if (key == "shrink") {
      o.shrink_to_data = v.cast<bool>();
    } else if (key == "shift") {
      const std::string sh = v.cast<std::string>();
      if (sh != "certified" && sh != "prop2")
        throw core::InputError({}, 0, key, "expected certified or prop2, got '" + sh + "'");
      o.shift = sh == "prop2" ? ab::ShiftRule::Proposition2 : ab::ShiftRule::Certified;
    } else if (key == "max_regions") {
      o.max_regions = toIntVector(v, key).at(0);
    } else if (key == "band_ratio") {
      o.band_ratio = toVector(v, key, 1)[0];
    } else if (key == "data_margin") {
      o.data_margin = toVector(v, key, 1)[0];
    } else if (key == "threads") {
      o.threads = toIntVector(v, key).at(0);
    } else if (key == "input_names" || key == "output_name") {
      continue;  // read by abstract() itself
    } else {
      throw py::type_error("abstract() got an unexpected keyword argument '" + key + "'");
    }
  }
  // The checks `discern abstract` makes on its command line.
  if (!o.pieces.empty() && o.pieces.size() != n)
    throw core::InputError({}, 0, "pieces", std::to_string(o.pieces.size()) + " values for " + std::to_string(n) + " inputs");
  for (int k : o.pieces)
    if (k < 1) throw core::InputError({}, 0, "pieces", "expected positive numbers of pieces");
  if (o.scaling == ab::ScalingMode::User && o.scales.size() != n)
    throw core::InputError({}, 0, "scales", "scaling='user' needs one scale per input");
  if (o.lipschitz && !(*o.lipschitz >= 0)) throw core::InputError({}, 0, "lipschitz", "expected a number >= 0");
  if (!(o.delta_q >= 0)) throw core::InputError({}, 0, "delta_q", "expected a number >= 0");
  if (!(o.resolution > 0)) throw core::InputError({}, 0, "resolution", "expected a number > 0");
  if (!(o.margin >= 0)) throw core::InputError({}, 0, "margin", "expected a number >= 0");
  if (o.max_regions < 0) throw core::InputError({}, 0, "max_regions", "expected a number >= 0");
  if (!(o.band_ratio > 0)) throw core::InputError({}, 0, "band_ratio", "expected a number > 0");
  return o;
}

py::dict regionDict(const ab::PwaRegion& r) {
  const std::size_t n = r.box.lo.size();
  py::dict d;
  d["lo"] = toArray(r.box.lo);
  d["hi"] = toArray(r.box.hi);
  d["S"] = toArray2d(r.S.data(), 2 * n, n);
  d["beta"] = toArray(r.beta);
  d["E_lo"] = toArray(r.planes.E_lo);
  d["F_lo"] = r.planes.F_lo;
  d["E_up"] = toArray(r.planes.E_up);
  d["F_up"] = r.planes.F_up;
  d["sigma"] = r.sigma;
  d["shift_up"] = r.shift_up;
  d["shift_lo"] = r.shift_lo;
  d["theta"] = r.theta;
  d["theta_lp"] = r.theta_lp;
  d["cell"] = r.cell;
  d["data_points"] = r.stats.data_points;
  d["band_mean"] = r.stats.band_mean;
  d["band_max"] = r.stats.band_max;
  return d;
}

py::dict soundnessDict(const ab::SoundnessReport& s) {
  return py::dict("ok"_a = s.ok, "max_violation"_a = s.max_violation, "lower_violation"_a = s.lower_violation,
                  "order_violation"_a = s.order_violation, "upper_violation"_a = s.upper_violation,
                  "data_violation"_a = s.data_violation, "points_checked"_a = s.points_checked,
                  "data_checked"_a = s.data_checked, "worst"_a = s.worst);
}

}  // namespace

PyAbstraction PyAbstraction::fromModel(apps::AbstractionModel model) {
  PyAbstraction a;
  a.bounds = std::make_shared<const ab::DataDrivenBounds>(model.samples, model.pwa.norm, model.pwa.lipschitz);
  a.model = std::move(model);
  return a;
}

PyAbstraction PyAbstraction::fromBuild(const ab::Abstraction& built, const ab::CsvColumns& columns,
                                       const std::string& source) {
  PyAbstraction a;
  a.model.pwa = built.pwa;
  a.model.samples = built.bounds->samples();
  a.model.columns = columns;
  a.model.source = source;
  a.bounds = built.bounds;
  a.soundness = built.soundness;
  a.build = py::dict("raw_points"_a = built.raw_points, "merged_points"_a = built.merged_points,
                     "lipschitz_estimated"_a = built.lipschitz_estimated,
                     "lipschitz_estimate"_a = built.lipschitz_estimate, "eps_q_scaled"_a = built.eps_q_scaled,
                     "seconds"_a = py::dict("preprocess"_a = built.seconds.preprocess,
                                            "lipschitz"_a = built.seconds.lipschitz,
                                            "bounds"_a = built.seconds.bounds,
                                            "partition"_a = built.seconds.partition,
                                            "soundness"_a = built.seconds.soundness));
  return a;
}

py::dict PyAbstraction::eval(const py::handle& points) const {
  const int n = model.pwa.dim();
  std::size_t rows = 0, cols = 0;
  const std::vector<double> raw = toRowMajor(points, "points", n == 1, rows, cols);
  if (cols != static_cast<std::size_t>(n))
    throw core::InputError({}, 0, "points", "expected " + std::to_string(n) + " columns, got " + std::to_string(cols));
  py::array_t<double> lo_pwa(rows), lo_d(rows), up_d(rows), up_pwa(rows);
  double* out[4] = {lo_pwa.mutable_data(), lo_d.mutable_data(), up_d.mutable_data(), up_pwa.mutable_data()};
  {
    py::gil_scoped_release release;
    std::vector<double> q(static_cast<std::size_t>(n));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t j = 0; j < rows; ++j) {
      // As `discern abstract eval`: the raw point scaled, the piecewise-affine bounds of its
      // region (NaN outside the domain), the data-driven bounds (Prop. 1) at the scaled point.
      model.pwa.scaling.toScaled(raw.data() + j * cols, q.data());
      double lo = 0.0, up = 0.0;
      if (!model.pwa.evaluate(q.data(), lo, up)) lo = up = nan;
      out[0][j] = lo;
      out[1][j] = bounds->lower(q.data());
      out[2][j] = bounds->upper(q.data());
      out[3][j] = up;
    }
  }
  return py::dict("f_lo_pwa"_a = lo_pwa, "f_lo_d"_a = lo_d, "f_up_d"_a = up_d, "f_up_pwa"_a = up_pwa);
}

void bindAbstraction(py::module_& m) {
  py::class_<PyAbstraction>(m, "Abstraction", R"doc(
A piecewise affine abstraction with its data-driven bounds (Prop. 1): regions
{q : S q <= beta} in scaled inputs s = (q - offset) / scale, each with the planes
E_lo s + F_lo <= f <= E_up s + F_up (the shift sigma included). eval(points) takes raw inputs.)doc")
      .def("eval", &PyAbstraction::eval, "points"_a, R"doc(
The four bounds at raw input points (M x n, or M for one input), as `discern abstract eval`:
a dict of arrays f_lo_pwa <= f_lo_d <= f_up_d <= f_up_pwa (the sandwich (15)); the
piecewise-affine ones are NaN outside the abstraction's domain.)doc")
      .def("save", [](const PyAbstraction& a, const py::handle& path) {
        if (a.soundness && !a.soundness->ok)
          throw core::InputError({}, 0, "soundness", "the abstraction violates its guarantee (" + a.soundness->worst + "); not saved");
        apps::saveAbstractionJson(pathOf(path), a.model);
      }, "path"_a, "writes the JSON of `discern abstract -o` (read by `discern abstract eval`)")
      .def_property_readonly("dim", [](const PyAbstraction& a) { return a.model.pwa.dim(); })
      .def_property_readonly("input_names", [](const PyAbstraction& a) { return a.model.columns.inputs; })
      .def_property_readonly("output_name", [](const PyAbstraction& a) { return a.model.columns.output; })
      .def_property_readonly("lipschitz", [](const PyAbstraction& a) { return a.model.pwa.lipschitz; },
                             "the Lipschitz constant of the bounds (scaled inputs)")
      .def_property_readonly("norm", [](const PyAbstraction& a) { return std::string(ab::toString(a.model.pwa.norm)); })
      .def_property_readonly("delta_q", [](const PyAbstraction& a) { return a.model.pwa.delta_q; })
      .def_property_readonly("resolution", [](const PyAbstraction& a) { return a.model.pwa.resolution; })
      .def_property_readonly("pieces", [](const PyAbstraction& a) { return a.model.pwa.pieces; })
      .def_property_readonly("scaling", [](const PyAbstraction& a) {
        return py::dict("offset"_a = toArray(a.model.pwa.scaling.offset), "scale"_a = toArray(a.model.pwa.scaling.scale));
      }, "s = (q - offset) / scale")
      .def_property_readonly("regions", [](const PyAbstraction& a) {
        py::list out;
        for (const ab::PwaRegion& r : a.model.pwa.regions) out.append(regionDict(r));
        return out;
      }, "per region (scaled inputs): lo, hi, S, beta, E_lo, F_lo, E_up, F_up, sigma, theta, ...")
      .def_property_readonly("raw_regions", [](const PyAbstraction& a) {
        py::list out;
        for (std::size_t i = 0; i < a.model.pwa.regions.size(); ++i) out.append(regionDict(a.model.pwa.rawRegion(i)));
        return out;
      }, "the regions in raw inputs (the conversion rounds: the guarantee is checked in scaled inputs)")
      .def_property_readonly("samples", [](const PyAbstraction& a) {
        const ab::SampleSet& s = a.model.samples;
        return py::dict("q"_a = toArray2d(s.inputs().data(), s.size(), static_cast<std::size_t>(s.dim())),
                        "p"_a = toArray(s.outputs()), "eps_q"_a = toArray(s.epsQ()), "eps_p"_a = toArray(s.epsP()));
      }, "the samples after pre-processing (Alg. 1), scaled inputs")
      .def_property_readonly("soundness", [](const PyAbstraction& a) -> py::object {
        if (!a.soundness) return py::none();
        return soundnessDict(*a.soundness);
      }, "the soundness check (15) of abstract() (None for a loaded abstraction)")
      .def_readonly("build", &PyAbstraction::build, "sizes, the estimate (3) and the stage times of abstract()")
      .def("__repr__", [](const PyAbstraction& a) {
        return "<discern.Abstraction " + std::to_string(a.model.pwa.dim()) + " inputs, " +
               std::to_string(a.model.pwa.regions.size()) + " regions, L = " + std::to_string(a.model.pwa.lipschitz) + ">";
      });

  m.def("abstract", [](const py::handle& q, const py::handle& p, const py::handle& eps_q, const py::handle& eps_p,
                       const std::string& norm, const py::kwargs& kwargs) {
    std::size_t rows = 0, n = 0;
    toRowMajor(q, "q", true, rows, n);
    ab::CsvColumns columns;
    py::object names = py::none();
    if (kwargs.contains("input_names")) names = kwargs["input_names"];
    columns.inputs = inputNames(names, n);
    columns.output = kwargs.contains("output_name") ? kwargs["output_name"].cast<std::string>() : "p";
    const ab::SampleSet raw = samplesOf(q, p, eps_q, eps_p, columns.inputs, columns.output);
    const ab::BuildOptions options = buildOptionsOf(kwargs, norm, n);
    if (py::isinstance<py::float_>(eps_q) || py::isinstance<py::int_>(eps_q)) columns.eps_q = eps_q.cast<double>();
    else columns.eps_q_column = "eps_q";
    if (py::isinstance<py::float_>(eps_p) || py::isinstance<py::int_>(eps_p)) columns.eps_p = eps_p.cast<double>();
    else columns.eps_p_column = "eps_p";
    ab::Abstraction built;
    {
      py::gil_scoped_release release;
      built = ab::build(raw, options);
    }
    return PyAbstraction::fromBuild(built, columns, options.source);
  }, "q"_a, "p"_a, "eps_q"_a = 0.0, "eps_p"_a = 0.0, "norm"_a = "inf", R"doc(
The abstraction of samples (q_j, p_j): input scaling, Alg. 1 (delta_q), the Lipschitz
constant (3), the bounds of Prop. 1, Alg. 3 with Alg. 2 per region, the soundness check (15).

q: N x n inputs (or N for one input); p: N outputs; eps_q, eps_p: noise bounds, one for every
sample or one per sample. norm: "inf", "1" or "2". Options, as in `discern abstract`:
lipschitz (None: estimated), lipschitz_factor, delta_q, pieces (per input, or one for all),
resolution, one_shot, scaling ("data-range", "raw", "user"), scales, input_noise (a raw noise
box for every sample), min_points, margin, shrink, bound_margin, shift ("certified", default,
or "prop2": Prop. 2's sigma), max_regions (adaptive refinement), band_ratio, data_margin, threads, input_names, output_name. The GIL is released while building.)doc");

  m.def("load_abstraction", [](const py::handle& path) {
    const std::string file = pathOf(path);
    apps::checkInputPath(file);
    return PyAbstraction::fromModel(apps::loadAbstractionJson(file));
  }, "path"_a, "reads the JSON of `discern abstract -o` (a malformed file raises InputError naming the field)");
}

}  // namespace discern::python
