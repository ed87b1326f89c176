// FinishDexterityPaths (dexterity_paths.h): the tables and summary of a complete folder.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/format.h"
#include "wsd/harness/dexterity_paths.h"
#include "wsd/harness/records.h"
#include "wsd/harness/results_folder.h"

namespace wsd {
namespace {

using Json = nlohmann::json;

// A case's values of every summarised column over the paths that reached the goal.
struct Cell {
  std::map<std::string, std::vector<double>> values;
  int reached = 0, runs = 0;
};

double Median(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string Fixed(double value, int digits) {
  if (!std::isfinite(value)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

void Finish(const std::string& out_dir) {
  const Json plan = Json::parse(ReadFile(out_dir + "/paths_plan.json", "DIR"));
  const Json meta = ReadMetaJson(out_dir, "DIR").json;
  const std::vector<std::map<std::string, std::string>> rows = ReadCsvRecords(out_dir + "/rows.csv", "DIR");
  std::vector<std::string> summarised = {"J1", "J2"};
  for (const std::string& measure : PathMeasureNames()) {
    summarised.push_back("mean_" + measure);
    summarised.push_back("min_" + measure);
  }

  // Cells per (scene, case) and per case over every scene ("all").
  std::vector<std::string> cases, scene_order = {"all"};
  std::map<std::pair<std::string, std::string>, std::string> case_of;  // (objective, planner) -> case
  for (const Json& entry : plan.at("cases")) {
    cases.push_back(entry.at("case").get<std::string>());
    case_of[{entry.at("objective").get<std::string>(), entry.at("planner").get<std::string>()}] = cases.back();
  }
  for (const Json& scene : plan.at("scenes")) scene_order.push_back(scene.at("name").get<std::string>());
  std::map<std::string, std::map<std::string, Cell>> cells;
  for (const auto& row : rows) {
    const auto found = case_of.find({row.at("objective"), row.at("planner")});
    if (found == case_of.end())
      throw InputError(out_dir + "/rows.csv", "objective", row.at("objective"), "is no case of paths_plan.json");
    Cell* cell[2] = {&cells[row.at("scene")][found->second], &cells["all"][found->second]};
    const bool reached = row.at("reached") == "1";
    for (Cell* c : cell) {
      ++c->runs;
      c->reached += reached;
      if (!reached) continue;
      for (const std::string& column : summarised)
        c->values[column].push_back(std::strtod(row.at(column).c_str(), nullptr));
    }
  }

  std::string table_csv = "scene,objective,reached,runs";
  for (const std::string& column : summarised) table_csv += "," + column;
  table_csv += "\n";
  Json table = Json::object();
  for (const std::string& scene : scene_order) {
    for (const std::string& name : cases) {
      Cell& cell = cells[scene][name];
      Json medians = Json::object();
      table_csv += scene + "," + name + "," + std::to_string(cell.reached) + "," + std::to_string(cell.runs);
      for (const std::string& column : summarised) {
        const double median = Median(cell.values[column]);
        medians[column] = std::isfinite(median) ? Json(median) : Json();
        table_csv += "," + FormatNumber(median);
      }
      table_csv += "\n";
      medians["reached"] = cell.reached;
      medians["runs"] = cell.runs;
      table[scene][name] = medians;
    }
  }
  WriteFileAtomically(out_dir + "/table.csv", table_csv);

  const double spacing = plan.at("scoring").at("spacing_m").get<double>();
  const int orientations = plan.at("scoring").at("orientations").get<int>();
  std::string markdown = "Medians over every path that reached the goal (" + std::to_string(scene_order.size() - 1) +
                         " scenes x " + std::to_string(plan.at("seeds").size()) +
                         " seeds; each path's mean and minimum over waypoints every " + Fixed(spacing, 2) +
                         " m; R over " + std::to_string(orientations) + " orientations).\n\n" +
                         "| objective | reached | J1 [rad] | mean p~ | mean R | min R | mean w | min w | mean 1/k |\n"
                         "|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& name : cases) {
    Cell& cell = cells["all"][name];
    const auto median = [&](const char* column) { return Median(cell.values[column]); };
    markdown += "| " + name + " | " + std::to_string(cell.reached) + "/" + std::to_string(cell.runs) + " | " +
                Fixed(median("J1"), 2) + " | " + Fixed(median("mean_density"), 3) + " | " +
                Fixed(median("mean_reachability"), 3) + " | " + Fixed(median("min_reachability"), 3) + " | " +
                Fixed(median("mean_manipulability"), 3) + " | " + Fixed(median("min_manipulability"), 3) + " | " +
                Fixed(median("mean_inverse_condition"), 3) + " |\n";
  }
  markdown += "\nPer scene: mean p~ / mean R / mean w (medians over the seeds).\n\n| scene |";
  for (const std::string& name : cases) markdown += " " + name + " |";
  markdown += "\n|---|";
  for (size_t k = 0; k < cases.size(); ++k) markdown += "---|";
  markdown += "\n";
  for (size_t s = 1; s < scene_order.size(); ++s) {
    markdown += "| " + scene_order[s] + " |";
    for (const std::string& name : cases) {
      Cell& cell = cells[scene_order[s]][name];
      markdown += " " + Fixed(Median(cell.values["mean_density"]), 3) + " / " +
                  Fixed(Median(cell.values["mean_reachability"]), 3) + " / " +
                  Fixed(Median(cell.values["mean_manipulability"]), 3) + " |";
    }
    markdown += "\n";
  }
  WriteFileAtomically(out_dir + "/table.md", markdown);
  std::printf("%s", markdown.c_str());

  const std::string config = meta.value("config_file", "");
  Json summary = plan;
  summary.erase("cases");
  summary["config"] = config;
  summary["plan"] =
      (std::filesystem::path(config).parent_path() / plan.at("plan").get<std::string>()).lexically_normal().string();
  summary["table"] = table;
  WriteFileAtomically(out_dir + "/summary.json", summary.dump(2) + "\n");
}

}  // namespace

void FinishDexterityPaths(const std::string& out_dir) {
  try {
    Finish(out_dir);
  } catch (const Json::exception& error) {  // a paths_plan.json or rows.csv not written by this kind
    throw InputError(out_dir + "/paths_plan.json", "DIR", "", std::string("does not match rows.csv: ") + error.what());
  } catch (const std::out_of_range& error) {
    throw InputError(out_dir + "/rows.csv", "DIR", "", "lacks a column of the dexterity-paths kind");
  }
}

}  // namespace wsd
