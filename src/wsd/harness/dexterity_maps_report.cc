#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>

#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/format.h"
#include "wsd/dexterity/plane_maps.h"
#include "wsd/dexterity/rank_correlation.h"
#include "wsd/harness/dexterity_maps.h"
#include "wsd/harness/records.h"
#include "wsd/harness/results_folder.h"

namespace wsd {
namespace {

using Json = nlohmann::json;

constexpr int kDisagreementsPerPair = 5;

struct Maps {
  std::map<std::string, std::vector<double>> values;
  std::map<std::string, double> seconds;
  std::vector<long long> reachable;  // grid indices with branches >= 1
};

struct Agreement {
  std::string a, b;
  double spearman = NAN;
  struct Point {
    long long index;
    double quantile_a, quantile_b;
  };
  std::vector<Point> disagreements;
};

Agreement Compare(const Maps& maps, const std::string& a, const std::string& b) {
  Agreement agreement;
  agreement.a = a;
  agreement.b = b;
  std::vector<double> va, vb;
  for (const long long k : maps.reachable) {
    va.push_back(maps.values.at(a)[k]);
    vb.push_back(maps.values.at(b)[k]);
  }
  if (va.size() < 2) return agreement;
  agreement.spearman = SpearmanCorrelation(va, vb);
  const std::vector<double> ra = AverageRanks(va), rb = AverageRanks(vb);
  const double scale = 1.0 / (va.size() - 1.0);
  std::vector<size_t> order(va.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t x, size_t y) { return std::abs(ra[x] - rb[x]) > std::abs(ra[y] - rb[y]); });
  for (size_t n = 0; n < order.size() && n < kDisagreementsPerPair; ++n) {
    const size_t k = order[n];
    agreement.disagreements.push_back({maps.reachable[k], (ra[k] - 1.0) * scale, (rb[k] - 1.0) * scale});
  }
  return agreement;
}

// Fills maps->values from map_<run>.csv: `rows` grid rows from `first_row` on.
void ReadRunMap(const std::string& path, long long offset, size_t points, Maps* maps, long long grid_points) {
  const std::string text = ReadFile(path, "DIR");
  std::vector<std::string> names;
  size_t line = 0;
  for (size_t start = 0; start < text.size(); ++line) {
    const size_t stop = text.find('\n', start);
    if (stop == std::string::npos) break;
    const std::vector<std::string> fields = ParseCsvLine(text.substr(start, stop - start));
    start = stop + 1;
    if (line == 0) {
      names = fields;
      for (const std::string& name : names) maps->values[name].resize(static_cast<size_t>(grid_points), NAN);
      continue;
    }
    if (fields.size() != names.size() || line > points) throw InputError(path, "DIR", "", "a malformed map file");
    for (size_t c = 0; c < names.size(); ++c)
      maps->values[names[c]][static_cast<size_t>(offset) + line - 1] = std::strtod(fields[c].c_str(), nullptr);
  }
  if (line != points + 1)
    throw InputError(path, "DIR", "", "holds " + std::to_string(line - 1) + " points, not " + std::to_string(points));
}

}  // namespace

void FinishDexterityMaps(const std::string& out_dir) {
  const Json plan = Json::parse(ReadFile(out_dir + "/maps_plan.json", "DIR"));
  const Json meta = ReadMetaJson(out_dir, "DIR").json;
  PlaneGrid grid;
  grid.z = plan["grid"]["plane_z"].get<double>();
  grid.step = plan["grid"]["step"].get<double>();
  grid.half_width = plan["grid"]["half_width"].get<double>();
  const std::vector<std::string> measures = plan["measures"].get<std::vector<std::string>>();
  Maps maps;
  std::map<std::string, double> group_seconds;
  std::string threads = "1";
  for (const auto& row : ReadCsvRecords(out_dir + "/rows.csv", "DIR")) {
    const long long first_row = std::atoll(row.at("first_row").c_str()), rows = std::atoll(row.at("rows").c_str());
    ReadRunMap(out_dir + "/map_" + row.at("run") + ".csv", first_row * grid.nx(), static_cast<size_t>(rows * grid.nx()),
               &maps, grid.size());
    group_seconds[row.at("group")] += std::strtod(row.at("time_s").c_str(), nullptr);
    threads = row.at("threads");
  }
  for (const std::string& name : measures) {
    const bool task = name != "reachability" && name != "density" && name != "density_mc" &&
                      name != "solution_count_mc" && name != "reach_density";
    maps.seconds[name] = group_seconds[task ? "task-orientation" : name];
  }
  const std::vector<double>& branches = maps.values.at("branches");
  for (long long k = 0; k < grid.size(); ++k)
    if (branches[static_cast<size_t>(k)] > 0) maps.reachable.push_back(k);

  std::string text = "x,y";
  for (const std::string& name : measures) text += "," + name;
  text += "\n";
  for (long long k = 0; k < grid.size(); ++k) {
    const Eigen::Vector3d point = grid.Point(k);
    text += FormatNumber(point.x()) + "," + FormatNumber(point.y());
    for (const std::string& name : measures) text += "," + FormatNumber(maps.values.at(name)[k]);
    text += "\n";
  }
  WriteFileAtomically(out_dir + "/maps.csv", text);

  std::string correlations = "measure_a,measure_b,spearman,points\n";
  std::string disagreements = "measure_a,measure_b,order,x,y,value_a,value_b,quantile_a,quantile_b\n";
  Json correlation_json = Json::array();
  std::printf("Spearman rank correlations over the reachable region (%zu points):\n", maps.reachable.size());
  for (size_t i = 0; i < measures.size(); ++i) {
    for (size_t j = i + 1; j < measures.size(); ++j) {
      const std::string &a = measures[i], &b = measures[j];
      const Agreement agreement = Compare(maps, a, b);
      correlations +=
          a + "," + b + "," + FormatNumber(agreement.spearman) + "," + std::to_string(maps.reachable.size()) + "\n";
      Json worst = Json::array();
      for (size_t n = 0; n < agreement.disagreements.size(); ++n) {
        const Agreement::Point& p = agreement.disagreements[n];
        const Eigen::Vector3d point = grid.Point(p.index);
        disagreements += a + "," + b + "," + std::to_string(n + 1) + "," + FormatNumber(point.x()) + "," +
                         FormatNumber(point.y()) + "," + FormatNumber(maps.values.at(a)[p.index]) + "," +
                         FormatNumber(maps.values.at(b)[p.index]) + "," + FormatNumber(p.quantile_a) + "," +
                         FormatNumber(p.quantile_b) + "\n";
        worst.push_back(
            {{"x", point.x()}, {"y", point.y()}, {"quantile_a", p.quantile_a}, {"quantile_b", p.quantile_b}});
      }
      correlation_json.push_back({{"measure_a", a},
                                  {"measure_b", b},
                                  {"spearman", std::isfinite(agreement.spearman) ? Json(agreement.spearman) : Json()},
                                  {"largest_disagreements", worst}});
      std::printf("  %-24s %-24s %+.3f", a.c_str(), b.c_str(), agreement.spearman);
      if (!agreement.disagreements.empty()) {
        const Agreement::Point& p = agreement.disagreements.front();
        const Eigen::Vector3d point = grid.Point(p.index);
        std::printf("   most apart at (%+.2f, %+.2f): quantiles %.2f vs %.2f", point.x(), point.y(), p.quantile_a,
                    p.quantile_b);
      }
      std::printf("\n");
    }
  }
  WriteFileAtomically(out_dir + "/correlations.csv", correlations);
  WriteFileAtomically(out_dir + "/disagreements.csv", disagreements);

  Json seconds = Json::object();
  for (const auto& [name, value] : maps.seconds) seconds[name] = value;
  Json summary = {{"config", meta.value("config_file", "")},
                  {"grid",
                   {{"plane_z", grid.z},
                    {"step", grid.step},
                    {"half_width", grid.half_width},
                    {"points_per_side", grid.nx()},
                    {"points", grid.size()}}},
                  {"orientations", plan["orientations"]},
                  {"orientation_set", "super-Fibonacci"},
                  {"joint_limit_deg", plan["joint_limit_deg"]},
                  {"planner_branch", plan["planner_branch"]},
                  {"reachable_points", maps.reachable.size()},
                  {"threads", std::atoi(threads.c_str())},
                  {"seconds", seconds},
                  {"monte_carlo", plan["monte_carlo"]},
                  {"correlations", correlation_json},
                  {"scene", plan["scene"]},
                  {"start_flange", plan["start_flange"]}};
  WriteFileAtomically(out_dir + "/summary.json", summary.dump(2) + "\n");
}

}  // namespace wsd
