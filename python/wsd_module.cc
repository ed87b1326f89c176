// The `wsd` Python module (pybind11; docs/python.md): robots, moments, workspace samples,
// densities and experiments from Python, numpy arrays in and out.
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

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/interrupt.h"
#include "wsd/core/resource_limits.h"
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

Chain Robot(const std::string& name) {
  try {
    return ResolveRobot(name, "name");
  } catch (const InputError& error) {
    if (error.source() != "command line") throw;  // a robot file's error names the file
    Fail("wsd.robot", error.key(), error.value(), error.problem());
  }
}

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
py::dict Moments(const Chain& chain, long long order, const std::string& backend, const py::kwargs& kwargs) {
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
py::dict ReachMapArrays(const Chain& chain, double cell, long long samples, long long seed, const std::string& sampler,
                        long long orientation_cells, const std::string& weight) {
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
py::object FitDensity(const Chain& chain, const std::string& method, const py::kwargs& kwargs) {
  py::dict density;
  density["method"] = method;
  for (const auto& item : kwargs) density[item.first] = item.second;
  const std::string text = py::str(py::module_::import("json").attr("dumps")(density));
  const std::unique_ptr<DensityMethod> spec =
      DensityMethodFromConfig(ConfigNode::Parse(text, "wsd.fit_density"), chain);
  DensityEstimate estimate;
  {
    py::gil_scoped_release release;
    estimate = spec->Estimate(chain, nullptr);
  }
  if (const GaussianMixture* mixture = estimate.density->mixture()) return py::cast(*mixture);
  if (const auto* maxent = dynamic_cast<const MaxEntDensity*>(estimate.density.get())) return py::cast(*maxent);
  throw InputError("wsd.fit_density", "method", method, "gives no density object (a grid: use a density experiment)");
}

// wsd.read_density: a mixture JSON or a max-entropy density file, told apart by its "method" member.
py::object ReadDensity(const std::string& path) {
  const std::string text = ReadFile(path, "path");
  bool maxent = false;
  try {
    const py::object root = py::module_::import("json").attr("loads")(text);
    maxent = py::isinstance<py::dict>(root) && root.attr("get")("method").equal(py::str("maxent"));
  } catch (const py::error_already_set&) {  // not JSON: the mixture reader names the file and the fault
  }
  if (maxent) return py::cast(MaxEntDensity::FromJson(text, path));
  return py::cast(GaussianMixture::FromJson(text, path));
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
  m.doc() = "wsd: workspace density approximation of robot manipulators";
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

  py::class_<Chain>(m, "Robot", "A serial chain: a preset, a robot YAML or a URDF (wsd.robot(...)).")
      .def_property_readonly("name", &Chain::name)
      .def_property_readonly("dof", &Chain::dof)
      .def_property_readonly("task_dim", &Chain::task_dim)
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
          py::arg("q"), "End-effector point at joint values q (radians / metres).")
      .def("__repr__", [](const Chain& chain) {
        return "<wsd.Robot " + chain.name() + ": " + std::to_string(chain.dof()) + " joints>";
      });

  m.def("robot", &Robot, py::arg("name"), "A preset (ur10e, planar-N), a robot YAML file or a URDF file.");
  m.def("presets", &PresetNames, "The preset names (planar-N for any N >= 1).");
  m.def("backends", &MomentBackend::Names, "Moment back-end names.");
  m.def("moments", &Moments, py::arg("robot"), py::arg("order"), py::arg("backend") = "exact",
        "Raw workspace moments E[x^k], |k| <= order: a dict of numpy arrays `exponents` (M × r), `values`, "
        "`stderr` (0 for deterministic back ends) and the work count `evaluations`. Keyword options are the "
        "back end's flags without dashes (wsd moments --help): samples, seed, sampler (monte-carlo), cells, "
        "angular_nodes (convolution), ...");
  m.def(
      "sample_workspace",
      [](const Chain& chain, long long n, long long seed) {
        RequireCount(n, "wsd.sample_workspace");
        const std::uint64_t s = Seed(seed, "wsd.sample_workspace");
        py::gil_scoped_release release;
        return SampleWorkspace(chain, n, s);
      },
      py::arg("robot"), py::arg("n"), py::arg("seed") = 1,
      "n end-effector points (n × r) at joints uniform on their limits, as the monte-carlo back end draws them.");

  py::class_<GaussianMixture>(m, "Mixture", "A Gaussian mixture in the robot's task space (base frame, metres).")
      .def_property_readonly("dim", &GaussianMixture::dim)
      .def_property_readonly("weights",
                             [](const GaussianMixture& mixture) {
                               Eigen::VectorXd weights(mixture.size());
                               for (int i = 0; i < mixture.size(); ++i) weights[i] = mixture.component(i).weight;
                               return weights;
                             })
      .def_property_readonly("means",
                             [](const GaussianMixture& mixture) {
                               Eigen::MatrixXd means(mixture.size(), mixture.dim());
                               for (int i = 0; i < mixture.size(); ++i)
                                 means.row(i) = mixture.component(i).mean.transpose();
                               return means;
                             })
      .def_property_readonly("covariances",
                             [](const GaussianMixture& mixture) {
                               const int k = mixture.size(), r = mixture.dim();
                               py::array_t<double> out({k, r, r});
                               auto c = out.mutable_unchecked<3>();
                               for (int i = 0; i < k; ++i)
                                 for (int a = 0; a < r; ++a)
                                   for (int b = 0; b < r; ++b) c(i, a, b) = mixture.component(i).covariance(a, b);
                               return out;
                             })
      .def("logpdf", &LogPdf<GaussianMixture>, py::arg("X"),
           "Log density at each row of X (N × r), vectorised; releases the GIL.")
      .def("sample", &Sample<GaussianMixture>, py::arg("n"), py::arg("seed") = 1,
           "n independent draws (n × r), deterministic in seed.")
      .def(
          "to_json", [](const GaussianMixture& mixture) { return mixture.ToJson(); },
          "Mixture JSON (docs/formats.md, \"Mixture JSON\"), as `wsd density` writes it.")
      .def_static(
          "from_json", [](const std::string& text) { return GaussianMixture::FromJson(text, "wsd.Mixture.from_json"); },
          py::arg("text"), "A mixture from mixture JSON text, validated.")
      .def("__len__", &GaussianMixture::size);

  py::class_<MaxEntDensity>(m, "MaxEntDensity",
                            "A maximum-entropy density: log p(x) = sum_k c_k z^k - log_normalizer on the support box, "
                            "z = transform (x - center) (docs/formats.md, \"Max-entropy density\").")
      .def_property_readonly("dim", &MaxEntDensity::dim)
      .def_property_readonly("order", &MaxEntDensity::order)
      .def_property_readonly("center", [](const MaxEntDensity& d) { return Eigen::VectorXd(d.center()); })
      .def_property_readonly("transform", [](const MaxEntDensity& d) { return Eigen::MatrixXd(d.transform()); })
      .def_property_readonly("lower", [](const MaxEntDensity& d) { return Eigen::VectorXd(d.lower()); })
      .def_property_readonly("upper", [](const MaxEntDensity& d) { return Eigen::VectorXd(d.upper()); })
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
      .def_property_readonly("log_normalizer", &MaxEntDensity::log_normalizer)
      .def_property_readonly(
          "solver", [](const MaxEntDensity& d) { return d.solver_json(); },
          "The fit's diagnostics as JSON text (the file's solver member); a weighted fit's `weight` member holds "
          "solution_count_scale, with which S(x) = solution_count_scale * exp(logpdf(x)).")
      .def("logpdf", &LogPdf<MaxEntDensity>, py::arg("X"),
           "Log density at each row of X (N × r), -inf outside the support; vectorised, releases the GIL.")
      .def("sample", &Sample<MaxEntDensity>, py::arg("n"), py::arg("seed") = 1,
           "n exact draws (n × r), deterministic in seed.")
      .def(
          "to_json", [](const MaxEntDensity& density) { return density.ToJson(); },
          "The max-entropy density file, as `wsd density --method maxent` writes it.")
      .def_static(
          "from_json",
          [](const std::string& text) { return MaxEntDensity::FromJson(text, "wsd.MaxEntDensity.from_json"); },
          py::arg("text"), "A max-entropy density from its file's text, validated.");

  m.def("fit_density", &FitDensity, py::arg("robot"), py::arg("method") = "agm-hom",
        "The workspace density: a wsd.Mixture (agm-hom, gaussian, batch, em) or a wsd.MaxEntDensity (maxent). "
        "Keyword options are those of `wsd density` and of a config's density map: order, depth, fitter, beta "
        "(agm-hom), batches (batch), components, samples, seed (em), order, moments, samples, seed, solver, "
        "cells (maxent).");
  m.def("read_density", &ReadDensity, py::arg("path"),
        "A density file written by `wsd density --out`: a wsd.Mixture or a wsd.MaxEntDensity, validated.");
  m.def("read_mixture", &GaussianMixture::ReadJsonFile, py::arg("path"),
        "A mixture JSON file (`wsd density --out`), validated; errors name the file.");
  m.def("reach_map", &ReachMapArrays, py::arg("robot"), py::arg("cell"), py::arg("samples") = 10000000LL,
        py::arg("seed") = 1, py::arg("sampler") = "pseudo", py::arg("orientation_cells") = 72LL,
        py::arg("weight") = "manipulability",
        "A solution-count and capability map without IK, as `wsd reach` builds it (docs/formats.md, \"Reach maps\"): "
        "a dict of numpy arrays S, S_stderr, R_bins, hits ([nx, ny, nz]), N ([nx, ny, nz, K], the solution count per "
        "pose cell) and the grid's lower corner and cell [m]. Cell (i, j, k) spans lower + [i, i + 1) * cell. "
        "Releases the GIL. The HDF5 file of `wsd reach` reads back with h5py.");
  m.def(
      "reach_query",
      [](const std::string& path, const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
        const CapabilityFile map = CapabilityFile::Read(path);
        const double n = map.SolutionCount(position, rotation);
        return py::make_tuple(n, n > 0.0);
      },
      py::arg("path"), py::arg("position"), py::arg("rotation") = Eigen::Matrix3d::Identity(),
      "(N, reachable) at the pose (position [m, 3 values; planar z ignored], rotation 3 x 3) from a capability.h5 "
      "written by `wsd reach`, as `wsd reach --map` answers it.");
  m.def("run", &Run, py::arg("config"), py::arg("out") = "", py::arg("resume") = "", py::arg("force") = false,
        py::arg("retry_failed") = false,
        "Runs an experiment or sweep file as `wsd run` does, into `out` (default results/<name>/<stamp>); "
        "returns the exit code (0 every run ok, 1 some failed).");
}
