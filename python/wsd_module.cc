// The `wsd` Python module (pybind11; docs/python.md): robots, moments, workspace samples,
// densities and experiments from Python, numpy arrays in and out (plans, dexterity maps and results
// folders: harness_binding.cc; the help texts: docstrings.h; the types: wsd.pyi).
//
// A robot argument is what `--robot` takes or a wsd.Robot (binding.h RobotArgument).
//
// Options go through the same parsers as the command line and configs: moment back-end keywords
// through the moment back-end registry (as flag text), fit_density keywords as a `density` map
// (DensityMethodFromConfig). Bad input raises ValueError carrying the InputError's one-line text —
// the command line's message, with the Python function and keyword where the CLI names a flag
// ("wsd.moments: samples = 0: ..."); file errors read exactly as on the command line. IoError
// raises OSError. Every call that computes releases the GIL, and checks for Ctrl-C between chunks of
// its work (core/interrupt.h: the GIL re-acquired for PyErr_CheckSignals at most every 50 ms), so a
// KeyboardInterrupt stops it within a chunk; logpdf is -inf at points beyond the reach of a double's
// quadratic form (|x| > 1e154, ±inf) and NaN only at points with a NaN coordinate.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <type_traits>

#include "binding.h"
#include "docstrings.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/interrupt.h"
#include "wsd/core/resource_limits.h"
#include "wsd/density/density_file.h"
#include "wsd/density/density_method.h"
#include "wsd/density/maxent_density.h"
#include "wsd/gmm/gaussian_mixture.h"
#include "wsd/harness/run_engine.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"
#include "wsd/moments/moment_cost.h"
#include "wsd/moments/monte_carlo_backend.h"
#include "wsd/reach/reach_map.h"
#include "wsd/reach/reach_map_file.h"

namespace py = pybind11;

namespace wsd {
namespace {

// An input error about an argument of the Python function `function`.
[[noreturn]] void Fail(const std::string& function, const std::string& key, const std::string& value,
                       const std::string& problem) {
  throw InputError(function, key, value, problem);
}

std::uint64_t Seed(long long seed, const std::string& function) {
  if (seed < 0) Fail(function, "seed", ToText(seed), "must be non-negative");
  return static_cast<std::uint64_t>(seed);
}

void RequireCount(long long n, const std::string& function) {
  if (n < 1 || n > kMaxHeldSamples) Fail(function, "n", ToText(n), "must be from 1 to " + ToText(kMaxHeldSamples));
}

}  // namespace

Chain ResolveRobotFor(const std::string& name, const std::string& function, const std::string& key) {
  try {
    return ResolveRobot(name, key);
  } catch (const InputError& error) {
    if (error.source() != "command line") throw;  // a robot file's error names the file
    Fail(function, error.key(), error.value(), error.problem());
  }
}

Chain RobotArgument(const py::handle& robot, const std::string& function, const std::string& key) {
  if (py::isinstance<Chain>(robot)) return robot.cast<Chain>();
  if (!py::isinstance<py::str>(robot) && !py::hasattr(robot, "__fspath__"))
    throw py::type_error(function + ": " + key + " = " + std::string(py::repr(robot)) +
                         ": expected a wsd.Robot, a preset name or a robot YAML or URDF path");
  return ResolveRobotFor(py::str(py::module_::import("os").attr("fspath")(robot)), function, key);
}

std::string JsonText(const py::handle& value) {
  // NumPy scalars and arrays are their Python numbers and lists, paths their text: json cannot write them.
  const py::cpp_function plain([](const py::handle& item) -> py::object {
    if (py::hasattr(item, "tolist")) return item.attr("tolist")();
    if (py::hasattr(item, "__fspath__")) return py::module_::import("os").attr("fspath")(item);
    throw py::type_error(std::string(py::repr(item)) + " is not a config value (a dict, list, str, number or bool)");
  });
  return py::str(py::module_::import("json").attr("dumps")(value, py::arg("default") = plain));
}

namespace {

Chain Robot(const py::object& name) { return RobotArgument(name, "wsd.robot", "name"); }

// A keyword value as a user would type it after its flag; the registry parses and checks it.
std::string FlagText(const py::handle& value) {
  if (py::isinstance<py::float_>(value)) {
    const double number = value.cast<double>();
    if (std::isfinite(number) && number == std::floor(number) && std::fabs(number) < 9e15) {
      return ToText(static_cast<long long>(number));  // samples=1e6
    }
    return py::str(py::repr(value));  // the shortest text that reads back to the same double
  }
  return py::str(value);
}

// wsd.moments: the back end and its options are selected and checked as `wsd moments` flags are.
py::dict Moments(const py::object& robot, long long order, const std::string& backend, const py::kwargs& kwargs) {
  const Chain chain = RobotArgument(robot, "wsd.moments");
  ValidateMomentOrder(order, "wsd.moments", "order");
  std::map<std::string, std::string> given;
  for (const auto& item : kwargs) given[py::str(item.first)] = FlagText(item.second);
  const OptionOrigin origin{"wsd.moments", "backend", ""};
  const Registry<MomentBackend>& backends = MomentBackends();
  const Selection selection = backends.Select(backend, given, origin);
  CheckMomentCost(selection, origin, chain, static_cast<int>(order));
  const std::unique_ptr<MomentBackend> method = backends.Create(selection);
  std::optional<MomentResult> result;
  try {
    py::gil_scoped_release release;
    result.emplace(method->Compute(chain, static_cast<int>(order)));
  } catch (const InputError& error) {
    RethrowLocated(error, origin);
  }
  const MomentSet& m = result->moments;
  if (!m.values().allFinite()) throw std::runtime_error("the moments of " + chain.name() + " are not finite");
  py::array_t<int> exponents({m.size(), m.dim()});
  auto e = exponents.mutable_unchecked<2>();
  for (int i = 0; i < m.size(); ++i)
    for (int axis = 0; axis < m.dim(); ++axis) e(i, axis) = m.basis().exponent(i)[axis];
  py::dict out;
  out["exponents"] = exponents;
  out["values"] = Eigen::VectorXd(m.values());
  out["stderr"] = Eigen::VectorXd(m.standard_errors());
  out["evaluations"] = result->evaluations;
  out["total_weight"] = result->total_weight;
  out["total_weight_stderr"] = result->total_weight_stderr;
  return out;
}

// wsd.reach_map: a solution-count and capability map (reach/reach_map.h) as numpy arrays.
py::dict ReachMapArrays(const py::object& robot, double cell, long long samples, long long seed,
                        const std::string& sampler, long long orientation_cells, const std::string& weight) {
  const Chain chain = RobotArgument(robot, "wsd.reach_map");
  ReachMapOptions options;
  options.cell = cell;
  options.samples = samples;
  options.seed = Seed(seed, "wsd.reach_map");
  if (sampler != "pseudo" && sampler != "sobol")
    throw InputError("wsd.reach_map", "sampler", sampler, "expected pseudo or sobol");
  options.sampler = sampler == "sobol" ? Sampler::kSobol : Sampler::kPseudo;
  options.orientation_cells = orientation_cells;
  options.weight = ParseSampleWeight(weight, "wsd.reach_map", "weight");
  try {
    ValidateReachMapOptions(chain, options);
  } catch (const InputError& error) {
    throw InputError("wsd.reach_map", error.key(), error.value(), error.problem());
  }
  CheckResources(ReachMapCost(chain, options), "wsd.reach_map", "cell", ToText(cell),
                 "the reach map of " + chain.name());
  std::optional<ReachMap> map;
  {
    py::gil_scoped_release release;
    map.emplace(BuildReachMap(chain, options));
  }
  const auto& shape = map->grid.shape;
  py::array_t<double> s({shape[0], shape[1], shape[2]}), s_err({shape[0], shape[1], shape[2]}),
      coverage({shape[0], shape[1], shape[2]});
  py::array_t<long long> hits({shape[0], shape[1], shape[2]});
  for (long long c = 0; c < map->grid.size(); ++c) {
    s.mutable_data()[c] = map->SolutionCount(c);
    s_err.mutable_data()[c] = map->SolutionCountStderr(c);
    coverage.mutable_data()[c] = map->OrientationCoverage(c);
    hits.mutable_data()[c] = map->hits[c];
  }
  py::dict out;
  out["lower"] = Eigen::VectorXd(map->grid.lower.head(map->grid.dim));
  out["cell"] = cell;
  out["S"] = s;
  out["S_stderr"] = s_err;
  out["R_bins"] = coverage;
  out["hits"] = hits;
  if (map->orientation_cells > 0) {
    const int k = map->orientation_cells;
    py::array_t<double> n({shape[0], shape[1], shape[2], static_cast<long long>(k)});
    for (long long c = 0; c < map->grid.size(); ++c)
      for (int j = 0; j < k; ++j) n.mutable_data()[c * k + j] = map->PoseSolutionCount(c, j);
    out["N"] = n;
  }
  return out;
}

// wsd.fit_density: method and keywords form a config's `density` map, parsed by DensityMethodFromConfig;
// a wsd.Mixture for the mixture methods, a wsd.MaxEntDensity for maxent.
py::object FitDensity(const py::object& robot, const std::string& method, const py::kwargs& kwargs) {
  const Chain chain = RobotArgument(robot, "wsd.fit_density");
  py::dict density;
  density["method"] = method;
  for (const auto& item : kwargs) density[item.first] = item.second;
  const std::unique_ptr<DensityMethod> spec =
      DensityMethodFromConfig(ConfigNode::Parse(JsonText(density), "wsd.fit_density"), chain);
  DensityEstimate estimate;
  {
    py::gil_scoped_release release;
    estimate = spec->Estimate(chain, nullptr);
  }
  if (const GaussianMixture* mixture = estimate.density->mixture()) return py::cast(*mixture);
  if (const auto* maxent = dynamic_cast<const MaxEntDensity*>(estimate.density.get())) return py::cast(*maxent);
  throw InputError("wsd.fit_density", "method", method, "gives no density object (a grid: use a density experiment)");
}

// wsd.read_density: a mixture JSON or a max-entropy density file (density/density_file.h).
py::object ReadDensity(const std::string& path) {
  const std::unique_ptr<Density> density = ReadDensityFile(path);
  if (const GaussianMixture* mixture = density->mixture()) return py::cast(*mixture);
  return py::cast(dynamic_cast<const MaxEntDensity&>(*density));
}

using Points = py::array_t<double, py::array::forcecast>;  // any layout; other dtypes converted

// The Python class of a model, for error messages: "wsd.Mixture" or "wsd.MaxEntDensity".
template <typename Model>
std::string ClassName() {
  return std::is_same_v<Model, GaussianMixture> ? "wsd.Mixture" : "wsd.MaxEntDensity";
}

// log p at each row of X (N × r), by the batched kernel on a column-major copy made without the GIL
// (from any strides: numpy's C order, the Fortran order of wsd's own arrays, views).
template <typename Model>
py::array_t<double> LogPdf(const Model& mixture, Points points) {
  if (points.ndim() != 2 || points.shape(1) != mixture.dim()) {
    std::string shape;
    for (py::ssize_t axis = 0; axis < points.ndim(); ++axis) shape += (axis ? ", " : "") + ToText(points.shape(axis));
    Fail(ClassName<Model>() + ".logpdf", "X", "array of shape (" + shape + ")",
         "points must be rows of " + ToText(mixture.dim()) + " coordinates");
  }
  constexpr py::ssize_t kBytes = sizeof(double);
  const auto whole = [&](int axis) { return points.strides(axis) > 0 && points.strides(axis) % kBytes == 0; };
  if (!whole(0) || !whole(1)) points = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
  const auto element_stride = [&](int axis) { return points.strides(axis) / kBytes; };
  const py::ssize_t rows = points.shape(0);
  const Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic> strides(element_stride(1), element_stride(0));
  py::array_t<double> out(rows);
  const double* in = points.data();
  double* result = out.mutable_data();
  {
    py::gil_scoped_release release;
    const Eigen::MatrixXd columns = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>(
        in, rows, mixture.dim(), strides);
    Eigen::Map<Eigen::VectorXd>(result, rows) = mixture.LogDensities(columns);
  }
  return out;
}

// n draws of the model (n × r), deterministic in seed; without the GIL.
template <typename Model>
Eigen::MatrixXd Sample(const Model& model, long long n, long long seed) {
  RequireCount(n, ClassName<Model>() + ".sample");
  const std::uint64_t s = Seed(seed, ClassName<Model>() + ".sample");
  py::gil_scoped_release release;
  return model.Sample(n, s);
}

// The exception Python's signal handler raised (KeyboardInterrupt for Ctrl-C), kept from the
// interrupt check until the call unwinds to the translator.
PyObject* pending_type = nullptr;
PyObject* pending_value = nullptr;
PyObject* pending_traceback = nullptr;

// core/interrupt.h's check: re-acquires the GIL for a moment and runs the interpreter's signal
// handlers; a handler that raised stops the call.
bool PythonInterrupted() {
  py::gil_scoped_acquire acquire;
  if (PyErr_CheckSignals() == 0) return false;
  Py_XDECREF(pending_type);
  Py_XDECREF(pending_value);
  Py_XDECREF(pending_traceback);
  PyErr_Fetch(&pending_type, &pending_value, &pending_traceback);
  return true;
}

int Run(const std::string& config, const std::string& out, const std::string& resume, bool force, bool retry_failed) {
  RunOptions options;
  options.file = config;
  options.out_dir = out;
  options.resume_dir = resume;
  options.force = force;
  options.retry_failed = retry_failed;
  py::gil_scoped_release release;
  return RunExperimentFile(options);
}

}  // namespace
}  // namespace wsd

PYBIND11_MODULE(wsd, m) {
  using namespace wsd;
  m.doc() = doc::kModule;
  SetInterruptCheck(&PythonInterrupted);
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const Interrupted&) {
      if (pending_type) {
        PyErr_Restore(pending_type, pending_value, pending_traceback);
        pending_type = pending_value = pending_traceback = nullptr;
      } else {
        PyErr_SetNone(PyExc_KeyboardInterrupt);
      }
    } catch (const InputError& input) {
      PyErr_SetString(PyExc_ValueError, input.what());
    } catch (const IoError& io) {
      PyErr_SetString(PyExc_OSError, io.what());
    }
  });

  py::class_<Chain>(m, "Robot", doc::kRobot)
      .def_property_readonly("name", &Chain::name, "The robot's name (the preset's, or the file's `name`).")
      .def_property_readonly("dof", &Chain::dof, "The number of joints.")
      .def_property_readonly("task_dim", &Chain::task_dim,
                             "The end-effector point's dimension: 3 (spatial) or 2 (planar).")
      .def_property_readonly(
          "limits",
          [](const Chain& chain) {
            Eigen::MatrixXd limits(chain.dof(), 2);
            for (int i = 0; i < chain.dof(); ++i) limits.row(i) << chain.joint(i).lower, chain.joint(i).upper;
            return limits;
          },
          "dof × 2 joint limits (radians; metres for prismatic joints).")
      .def(
          "position",
          [](const Chain& chain, const Eigen::VectorXd& q) {
            if (q.size() != chain.dof()) {
              Fail("wsd.Robot.position", "q", ToText(q.size()) + " values",
                   "one value per joint (" + ToText(chain.dof()) + ")");
            }
            return Eigen::VectorXd(chain.Position(q).head(chain.task_dim()));
          },
          py::arg("q"), doc::kRobotPosition)
      .def("__repr__", [](const Chain& chain) {
        return "<wsd.Robot " + chain.name() + ": " + std::to_string(chain.dof()) + " joints>";
      });

  m.def("robot", &Robot, py::arg("name"), doc::kRobotFunction);
  m.def("presets", &PresetNames, doc::kPresets);
  m.def("backends", &MomentBackend::Names, doc::kBackends);
  m.def("moments", &Moments, py::arg("robot"), py::arg("order"), py::arg("backend") = "exact", doc::kMoments);
  m.def(
      "sample_workspace",
      [](const py::object& robot, long long n, long long seed) {
        const Chain chain = RobotArgument(robot, "wsd.sample_workspace");
        RequireCount(n, "wsd.sample_workspace");
        const std::uint64_t s = Seed(seed, "wsd.sample_workspace");
        py::gil_scoped_release release;
        return SampleWorkspace(chain, n, s);
      },
      py::arg("robot"), py::arg("n"), py::arg("seed") = 1, doc::kSampleWorkspace);

  py::class_<GaussianMixture>(m, "Mixture", doc::kMixture)
      .def_property_readonly("dim", &GaussianMixture::dim, "The task-space dimension r.")
      .def_property_readonly(
          "weights",
          [](const GaussianMixture& mixture) {
            Eigen::VectorXd weights(mixture.size());
            for (int i = 0; i < mixture.size(); ++i) weights[i] = mixture.component(i).weight;
            return weights;
          },
          "K component weights, summing to 1.")
      .def_property_readonly(
          "means",
          [](const GaussianMixture& mixture) {
            Eigen::MatrixXd means(mixture.size(), mixture.dim());
            for (int i = 0; i < mixture.size(); ++i) means.row(i) = mixture.component(i).mean.transpose();
            return means;
          },
          "K x r component means [m].")
      .def_property_readonly(
          "covariances",
          [](const GaussianMixture& mixture) {
            const int k = mixture.size(), r = mixture.dim();
            py::array_t<double> out({k, r, r});
            auto c = out.mutable_unchecked<3>();
            for (int i = 0; i < k; ++i)
              for (int a = 0; a < r; ++a)
                for (int b = 0; b < r; ++b) c(i, a, b) = mixture.component(i).covariance(a, b);
            return out;
          },
          "K x r x r component covariances [m^2].")
      .def("logpdf", &LogPdf<GaussianMixture>, py::arg("X"), doc::kLogPdf)
      .def("sample", &Sample<GaussianMixture>, py::arg("n"), py::arg("seed") = 1, doc::kSample)
      .def(
          "to_json", [](const GaussianMixture& mixture) { return mixture.ToJson(); }, doc::kToJson)
      .def_static(
          "from_json", [](const std::string& text) { return GaussianMixture::FromJson(text, "wsd.Mixture.from_json"); },
          py::arg("text"), doc::kFromJson)
      .def("__len__", &GaussianMixture::size, "The number of components K.");

  py::class_<MaxEntDensity>(m, "MaxEntDensity", doc::kMaxEnt)
      .def_property_readonly("dim", &MaxEntDensity::dim, "The task-space dimension.")
      .def_property_readonly("order", &MaxEntDensity::order, "The highest total degree of the monomials.")
      .def_property_readonly(
          "center", [](const MaxEntDensity& d) { return Eigen::VectorXd(d.center()); }, "The centre of z [m].")
      .def_property_readonly(
          "transform", [](const MaxEntDensity& d) { return Eigen::MatrixXd(d.transform()); },
          "The matrix of z = transform (x - center) [1/m].")
      .def_property_readonly(
          "lower", [](const MaxEntDensity& d) { return Eigen::VectorXd(d.lower()); },
          "The support box's lower corner [m].")
      .def_property_readonly(
          "upper", [](const MaxEntDensity& d) { return Eigen::VectorXd(d.upper()); },
          "The support box's upper corner [m].")
      .def_property_readonly(
          "coefficients", [](const MaxEntDensity& d) { return Eigen::VectorXd(d.coefficients()); },
          "c_k in the order of `exponents`.")
      .def_property_readonly(
          "exponents",
          [](const MaxEntDensity& d) {
            const MonomialBasis basis(d.dim(), d.order());
            py::array_t<int> out({basis.size(), d.dim()});
            auto e = out.mutable_unchecked<2>();
            for (int k = 0; k < basis.size(); ++k)
              for (int a = 0; a < d.dim(); ++a) e(k, a) = basis.exponent(k)[a];
            return out;
          },
          "Monomial exponents of z, one row per coefficient.")
      .def_property_readonly("log_normalizer", &MaxEntDensity::log_normalizer, "log of the normalising integral.")
      .def_property_readonly(
          "solver", [](const MaxEntDensity& d) { return d.solver_json(); },
          "The fit's diagnostics as JSON text (the file's solver member); a weighted fit's `weight` member holds "
          "solution_count_scale, with which S(x) = solution_count_scale * exp(logpdf(x)).")
      .def("logpdf", &LogPdf<MaxEntDensity>, py::arg("X"), doc::kLogPdf)
      .def("sample", &Sample<MaxEntDensity>, py::arg("n"), py::arg("seed") = 1, doc::kSample)
      .def(
          "to_json", [](const MaxEntDensity& density) { return density.ToJson(); }, doc::kToJson)
      .def_static(
          "from_json",
          [](const std::string& text) { return MaxEntDensity::FromJson(text, "wsd.MaxEntDensity.from_json"); },
          py::arg("text"), doc::kFromJson);

  m.def("fit_density", &FitDensity, py::arg("robot"), py::arg("method") = "agm-hom", doc::kFitDensity);
  m.def("read_density", &ReadDensity, py::arg("path"), doc::kReadDensity);
  m.def("read_mixture", &GaussianMixture::ReadJsonFile, py::arg("path"), doc::kReadMixture);
  m.def("reach_map", &ReachMapArrays, py::arg("robot"), py::arg("cell"), py::arg("samples") = 10000000LL,
        py::arg("seed") = 1, py::arg("sampler") = "pseudo", py::arg("orientation_cells") = 72LL,
        py::arg("weight") = "manipulability", doc::kReachMap);
  m.def(
      "reach_query",
      [](const std::string& path, const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
        const CapabilityFile map = CapabilityFile::Read(path);
        const double n = map.SolutionCount(position, rotation);
        return py::make_tuple(n, n > 0.0);
      },
      py::arg("path"), py::arg("position"), py::arg("rotation") = Eigen::Matrix3d::Identity(), doc::kReachQuery);
  m.def("run", &Run, py::arg("config"), py::arg("out") = "", py::arg("resume") = "", py::arg("force") = false,
        py::arg("retry_failed") = false, doc::kRun);
  DefineHarnessFunctions(m);
}
