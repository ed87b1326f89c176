// wsd.plan, wsd.dexterity_map and wsd.read_results (docs/python.md): the harness from Python.
//
// wsd.plan runs a plan config through the sweep engine of `wsd run` and `wsd plan`
// (harness/run_engine.h) into a results folder and reads its records back from rows.csv and the
// path files, so its numbers are the command line's bit for bit (every number there is written in
// shortest round-trip form and read back by strtod). wsd.dexterity_map makes a dexterity-maps config
// and computes its maps in memory by the kind's own code (harness/dexterity_maps.h). wsd.read_results
// reads rows.csv and meta.json of any results folder, types its columns and gives them their roles
// (tools/gate/roles.json, compiled in; the folder's own roles.json first, as tools/gate/roles.py
// reads them).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "binding.h"
#include "docstrings.h"
#include "roles_json.h"
#include "wsd/core/angles.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/parse.h"
#include "wsd/core/resource_limits.h"
#include "wsd/harness/dexterity_maps.h"
#include "wsd/harness/plan_choices.h"
#include "wsd/harness/plan_experiment.h"
#include "wsd/harness/records.h"
#include "wsd/harness/results_folder.h"
#include "wsd/harness/run_engine.h"

namespace py = pybind11;

namespace wsd {
namespace {

namespace fs = std::filesystem;

std::string PathText(const py::handle& path) { return py::str(py::module_::import("os").attr("fspath")(path)); }

// A CSV file of the harness (records.h): its header and the fields of its whole records (a torn
// last line is left out, as the engine leaves it).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

CsvTable ReadTable(const std::string& path, const std::string& key) {
  const std::string text = ReadFile(path, key);
  CsvTable table;
  long long line = 0;
  for (size_t start = 0, stop; (stop = text.find('\n', start)) != std::string::npos; start = stop + 1) {
    std::vector<std::string> fields = ParseCsvLine(text.substr(start, stop - start));
    if (++line == 1) {
      table.header = std::move(fields);
    } else if (fields.size() != table.header.size()) {
      throw InputError(path, "line " + ToText(line), "",
                       ToText(fields.size()) + " fields under a header of " + ToText(table.header.size()));
    } else {
      table.rows.push_back(std::move(fields));
    }
  }
  if (table.header.empty()) throw InputError(path, key, "", "has no header line");
  return table;
}

// A column is integer when every field is a plain decimal integer, a number when every field that
// is not empty is one (empty fields are NaN; a column with no value at all too, as pandas reads it),
// and text otherwise.
enum class ColumnType { kInteger, kNumber, kText };

bool IsIntegerText(const std::string& text) {
  const size_t sign = !text.empty() && (text[0] == '-' || text[0] == '+');
  return text.size() > sign && text.size() - sign <= 18 &&
         text.find_first_not_of("0123456789", sign) == std::string::npos;
}

bool IsNumberText(const std::string& text) {
  return ParseNumber(text).value.has_value() || text == "nan" || text == "inf" || text == "-inf";
}

ColumnType TypeOf(const CsvTable& table, size_t column) {
  bool integer = !table.rows.empty();
  for (const std::vector<std::string>& row : table.rows) {
    const std::string& text = row[column];
    if (text.empty()) {
      integer = false;
    } else if (!IsNumberText(text)) {
      return ColumnType::kText;
    } else {
      integer = integer && IsIntegerText(text);
    }
  }
  return integer ? ColumnType::kInteger : ColumnType::kNumber;
}

// One field as Python: None when empty, else an int, a float or a str by its column's type.
py::object Cell(const std::string& text, ColumnType type) {
  if (text.empty()) return py::none();
  if (type == ColumnType::kInteger) return py::int_(std::strtoll(text.c_str(), nullptr, 10));
  if (type == ColumnType::kNumber) return py::float_(std::strtod(text.c_str(), nullptr));
  return py::str(text);
}

// One column as a numpy array: int64, float64 (NaN where empty) or object (str; "" where empty).
py::object ColumnArray(const CsvTable& table, size_t column, ColumnType type) {
  const py::ssize_t n = static_cast<py::ssize_t>(table.rows.size());
  if (type == ColumnType::kInteger) {
    py::array_t<long long> values(n);
    for (py::ssize_t i = 0; i < n; ++i)
      values.mutable_data()[i] = std::strtoll(table.rows[i][column].c_str(), nullptr, 10);
    return std::move(values);
  }
  if (type == ColumnType::kNumber) {
    py::array_t<double> values(n);
    for (py::ssize_t i = 0; i < n; ++i) {
      const std::string& text = table.rows[i][column];
      values.mutable_data()[i] = text.empty() ? NAN : std::strtod(text.c_str(), nullptr);
    }
    return std::move(values);
  }
  py::list texts;
  for (const std::vector<std::string>& row : table.rows) texts.append(row[column]);
  return py::module_::import("numpy").attr("array")(texts, py::arg("dtype") = "object");
}

// The named columns of a numeric table as an N × k array of doubles (the path files' x, y, z, q1…qn).
py::array_t<double> NumberColumns(const CsvTable& table, const std::vector<std::string>& names,
                                  const std::string& path) {
  std::vector<size_t> columns;
  for (const std::string& name : names) {
    const auto found = std::find(table.header.begin(), table.header.end(), name);
    if (found == table.header.end()) throw InputError(path, "header", "", "has no column " + name);
    columns.push_back(static_cast<size_t>(found - table.header.begin()));
  }
  py::array_t<double> values({static_cast<py::ssize_t>(table.rows.size()), static_cast<py::ssize_t>(names.size())});
  auto out = values.mutable_unchecked<2>();
  for (size_t i = 0; i < table.rows.size(); ++i)
    for (size_t k = 0; k < columns.size(); ++k) out(i, k) = std::strtod(table.rows[i][columns[k]].c_str(), nullptr);
  return values;
}

// The folder wsd.plan runs into when out is None, removed with everything in it when the call ends.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string pattern = (fs::temp_directory_path() / "wsd-plan-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw IoError(pattern, std::string("cannot create folder: ") + std::strerror(errno));
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// wsd.plan's config: a dict, YAML text (a str holding a line break or ": ", or starting with '{') or
// the path of a YAML file (str or os.PathLike). *file is what names it: the path, else "wsd.plan".
ConfigNode PlanConfig(const py::handle& config, std::string* file) {
  *file = "wsd.plan";
  if (py::isinstance<py::dict>(config)) return ConfigNode::Parse(JsonText(config), *file);
  if (!py::isinstance<py::str>(config) && !py::hasattr(config, "__fspath__"))
    throw py::type_error("wsd.plan: config = " + std::string(py::repr(config)) +
                         ": expected a dict, YAML text or the path of a YAML file");
  const std::string text = PathText(config);
  const bool yaml =
      py::isinstance<py::str>(config) &&
      (text.find('\n') != std::string::npos || text.find(": ") != std::string::npos || text.rfind('{', 0) == 0);
  if (yaml) return ConfigNode::Parse(text, *file);
  *file = text;
  return ConfigNode::LoadFile(text);
}

// One record per row of the plan's rows.csv, with its path file's joints and points (None without one).
py::list PlanRecords(const std::string& out_dir, const ConfigNode& config) {
  const CsvTable table = ReadTable(out_dir + "/rows.csv", "out");
  std::optional<PlanExperiment> experiment;
  {
    const LimitsScope scope;                            // parsing the config applies its `limits:`
    experiment.emplace(PlanExperiment::Parse(config));  // no fit: the run list and its file names
  }
  std::vector<std::string> joints;
  for (int i = 1; i <= experiment->chain.dof(); ++i) joints.push_back("q" + std::to_string(i));
  std::vector<ColumnType> types;
  for (size_t c = 0; c < table.header.size(); ++c) types.push_back(TypeOf(table, c));
  py::list records;
  for (const std::vector<std::string>& row : table.rows) {
    py::dict record;
    for (size_t c = 0; c < row.size(); ++c) record[py::str(table.header[c])] = Cell(row[c], types[c]);
    const std::string path =
        out_dir + "/path_" + experiment->RunStem(std::strtoll(row[0].c_str(), nullptr, 10)) + ".csv";
    record["joints"] = py::none();
    record["points"] = py::none();
    if (!FileKind(path).empty()) {
      const CsvTable nodes = ReadTable(path, "out");
      record["joints"] = NumberColumns(nodes, joints, path);
      record["points"] = NumberColumns(nodes, {"x", "y", "z"}, path);
    }
    records.append(record);
  }
  return records;
}

py::list Plan(const py::object& config_argument, const py::object& out, bool force) {
  RunOptions options;
  const ConfigNode config = PlanConfig(config_argument, &options.file);
  RequirePlanKind(config);
  if (config.Has("sweep"))  // the records map to the runs of one config
    config["sweep"].Fail("wsd.plan runs one plan config; run a sweep with wsd.run and read it with wsd.read_results");
  options.config = config;
  options.force = force;
  std::optional<TemporaryFolder> temporary;
  if (out.is_none()) temporary.emplace();
  options.out_dir = temporary ? temporary->path() : PathText(out);
  options.report_folder = !temporary;  // the temporary folder is gone when the call returns
  try {
    py::gil_scoped_release release;
    RunExperimentFile(options);
  } catch (const InputError& error) {
    if (error.key() != "--out") throw;
    throw InputError(error.source(), "out", error.value(), error.problem());
  }
  return PlanRecords(options.out_dir, config);
}

// wsd.dexterity_map: a dexterity-maps config of the arguments; its maps as [ny, nx] arrays.
py::dict DexterityMapArrays(const py::object& robot, const py::object& plane_z, double step, double half_width,
                            long long orientations, const py::object& density, const std::vector<double>& start_deg,
                            double joint_limits_deg, const py::object& measures) {
  const Chain chain = RobotArgument(robot, "wsd.dexterity_map");
  py::dict task;
  task["start_joints_deg"] = start_deg;
  task["joint_limits_deg"] = joint_limits_deg;
  if (!plane_z.is_none()) {
    task["plane_z"] = plane_z;
  } else if (chain.dof() == static_cast<int>(start_deg.size())) {  // the start's flange height
    Eigen::VectorXd start(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) start[i] = Radians(start_deg[i]);
    task["plane_z"] = chain.Position(start).z();
  }
  py::dict config;
  config["kind"] = "dexterity-maps";
  config["robot"] = chain.name();  // replaced by `chain`; names the robot in messages
  config["task"] = task;
  config["grid"] = py::dict(py::arg("step") = step, py::arg("half_width") = half_width);
  config["orientations"] = orientations;
  if (py::isinstance<py::str>(density))
    config["density"] = py::dict(py::arg("method") = density);
  else if (!density.is_none())
    config["density"] = density;
  config["measures"] =
      measures.is_none()
          ? py::cast(std::vector<std::string>{"density", "reachability", "manipulability", "inverse_condition"})
          : measures;
  const ConfigNode node = ConfigNode::Parse(JsonText(config), "wsd.dexterity_map");
  std::optional<DexterityMaps> maps;
  {
    py::gil_scoped_release release;
    maps.emplace(ComputeDexterityMaps(node, &chain));
  }
  const int nx = maps->grid.nx();
  Eigen::VectorXd axis(nx);
  for (int i = 0; i < nx; ++i) axis[i] = maps->grid.Point(i).x();
  py::dict out;
  out["x"] = axis;
  out["y"] = axis;
  out["plane_z"] = maps->grid.z;
  std::vector<std::string> names = maps->measures;  // in maps.csv's column order, then the branches
  names.push_back("branches");
  for (const std::string& name : names) {
    const std::vector<double>& values = maps->values.at(name);
    py::array_t<double> map({nx, nx});
    std::copy(values.begin(), values.end(), map.mutable_data());  // index j * nx + i: row j is y_j
    out[py::str(name)] = map;
  }
  return out;
}

// The rules of one table {ROLE: [NAME] or {NAME: OPTIONS}} as (pattern, role) in declaration order.
void AddRules(const nlohmann::ordered_json& spec, std::vector<std::pair<std::string, std::string>>* rules) {
  if (!spec.is_object()) return;
  for (const auto& [role, entries] : spec.items()) {
    if (entries.is_array())
      for (const auto& name : entries) rules->emplace_back(name.get<std::string>(), role);
    else if (entries.is_object())
      for (const auto& [name, options] : entries.items()) rules->emplace_back(name, role);
  }
}

// {column: role} of rows.csv: the first rule whose pattern matches the whole column name (Python's
// re.fullmatch, as roles.py): the folder's own roles.json, then its kind's, then every rows.csv's.
py::dict ColumnRoles(const std::string& folder, const std::string& kind, const std::vector<std::string>& header) {
  std::vector<std::pair<std::string, std::string>> rules;
  const std::string own = folder + "/roles.json";
  if (!FileKind(own).empty()) {
    const auto json = nlohmann::ordered_json::parse(ReadFile(own, "folder"), nullptr, false);
    if (!json.is_object()) throw InputError(own, "folder", "", "expected an object {table file: roles}");
    if (json.contains("rows.csv")) AddRules(json["rows.csv"], &rules);
  }
  const auto roles = nlohmann::ordered_json::parse(kRolesJson);
  if (roles["kinds"].contains(kind) && roles["kinds"][kind].contains("rows.csv"))
    AddRules(roles["kinds"][kind]["rows.csv"], &rules);
  AddRules(roles["every_rows_csv"], &rules);
  const py::object fullmatch = py::module_::import("re").attr("fullmatch");
  py::dict result;
  for (const std::string& column : header) {
    py::object role = py::none();
    for (const auto& [pattern, name] : rules) {
      if (!fullmatch(pattern, column).is_none()) {
        role = py::str(name);
        break;
      }
    }
    result[py::str(column)] = role;
  }
  return result;
}

py::object ReadResults(const py::object& folder_argument) {
  const std::string folder = PathText(folder_argument);
  std::error_code error;
  if (!fs::is_directory(folder, error) || !IsRegularFile(folder + "/meta.json") || !IsRegularFile(folder + "/rows.csv"))
    throw InputError("wsd.read_results", "folder", folder,
                     "not a wsd results folder (one holds meta.json and rows.csv, as `wsd run` writes them)");
  const ResultsMeta meta = ReadMetaJson(folder, "folder");
  const CsvTable table = ReadTable(folder + "/rows.csv", "folder");
  const std::vector<std::string>& header = table.header;
  const size_t n = header.size();
  if (n < 4 || header[0] != "run" || header[1] != "run_key" || header[n - 2] != "status" || header[n - 1] != "error")
    throw InputError(folder + "/rows.csv", "header", "",
                     "not the rows.csv of a wsd results folder (run, run_key, ..., status, error)");
  py::dict columns;
  for (size_t c = 0; c < n; ++c) columns[py::str(header[c])] = ColumnArray(table, c, TypeOf(table, c));
  py::dict attrs;
  attrs["meta"] = py::module_::import("json").attr("loads")(meta.json.dump());
  attrs["roles"] = ColumnRoles(folder, meta.json.value("kind", ""), header);
  py::object result;
  try {
    result = py::module_::import("pandas").attr("DataFrame")(columns);
  } catch (const py::error_already_set& error) {
    if (!error.matches(PyExc_ImportError)) throw;
    result = py::module_::import("wsd").attr("Columns")(columns);
  }
  result.attr("attrs") = attrs;
  return result;
}

}  // namespace

void DefineHarnessFunctions(py::module_& m) {
  const py::object type = py::reinterpret_borrow<py::object>(reinterpret_cast<PyObject*>(&PyType_Type));
  const py::object dict = py::reinterpret_borrow<py::object>(reinterpret_cast<PyObject*>(&PyDict_Type));
  m.attr("Columns") = type("Columns", py::make_tuple(dict),
                           py::dict(py::arg("__doc__") = doc::kColumns, py::arg("__module__") = "wsd"));
  m.def("plan", &Plan, py::arg("config"), py::arg("out") = py::none(), py::arg("force") = false, doc::kPlan);
  m.def("dexterity_map", &DexterityMapArrays, py::arg("robot"), py::arg("plane_z") = py::none(), py::arg("step") = 0.02,
        py::arg("half_width") = 1.46, py::arg("orientations") = 512LL, py::arg("density") = py::none(),
        py::arg("start_joints_deg") = std::vector<double>{0, 0, -15, -75, 90, 225}, py::arg("joint_limits_deg") = 360.0,
        py::arg("measures") = py::none(), doc::kDexterityMap);
  m.def("read_results", &ReadResults, py::arg("folder"), doc::kReadResults);
}

}  // namespace wsd
