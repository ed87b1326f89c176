// `wsd run` on dexterity-maps experiments: bad input (an unknown measure, a grid step <= 0, an empty
// orientation set) is exit code 2 with one line naming the file, key and value and no output folder;
// a small map run writes every output, with R in [0, 1] and p~ in [0, 1].
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"

namespace {

using wsd::cli_test::CliFixture;
using wsd::cli_test::Outcome;
using wsd::cli_test::RunWsd;

std::string Config(const std::string& grid = "{step: 0.2, half_width: 1.4}", const std::string& orientations = "32",
                   const std::string& measures = "[density, density_mc, reachability, manipulability]") {
  return "kind: dexterity-maps\nrobot: ur10e\ndensity: {method: gaussian}\n"
         "task: {plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225]}\n"
         "grid: " +
         grid + "\norientations: " + orientations +
         "\nmonte_carlo: {samples: 20000, slab: 0.05}\n"
         "measures: " +
         measures + "\nscene: {obstacles: [{type: disc, center: [0.0, 0.0], radius: 0.30}]}\n";
}

class DexterityCliTest : public CliFixture {
 protected:
  DexterityCliTest() : CliFixture("wsd_dexterity_") {}
  void ExpectBadInput(const std::string& config, const std::vector<std::string>& fragments) const {
    ExpectBadRunConfig("maps.yaml", config, fragments);
  }
};

TEST_F(DexterityCliTest, UnknownMeasure) {
  ExpectBadInput(Config("{step: 0.2}", "32", "[reachability, dexterousness]"), {"measures[1]", "dexterousness"});
}

TEST_F(DexterityCliTest, GridStepNotPositive) {
  ExpectBadInput(Config("{step: 0}"), {"grid.step", "0"});
  ExpectBadInput(Config("{step: -0.02}"), {"grid.step", "-0.02"});
}

TEST_F(DexterityCliTest, EmptyOrientationSet) { ExpectBadInput(Config("{step: 0.2}", "0"), {"orientations", "0"}); }

// Ranks 1 … n with ties averaged, and Pearson's correlation of the ranks, in long double: an
// independent Spearman for the maps.csv check below.
std::vector<long double> Ranks(const std::vector<double>& values) {
  std::vector<size_t> order(values.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return values[a] < values[b]; });
  std::vector<long double> ranks(values.size());
  for (size_t start = 0; start < order.size();) {
    size_t stop = start;
    while (stop + 1 < order.size() && values[order[stop + 1]] == values[order[start]]) ++stop;
    for (size_t k = start; k <= stop; ++k) ranks[order[k]] = (start + stop) / 2.0L + 1.0L;
    start = stop + 1;
  }
  return ranks;
}

long double Spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const std::vector<long double> ra = Ranks(a), rb = Ranks(b);
  const long double n = static_cast<long double>(a.size()), mean = (n + 1.0L) / 2.0L;
  long double ab = 0.0L, aa = 0.0L, bb = 0.0L;
  for (size_t k = 0; k < a.size(); ++k) {
    ab += (ra[k] - mean) * (rb[k] - mean);
    aa += (ra[k] - mean) * (ra[k] - mean);
    bb += (rb[k] - mean) * (rb[k] - mean);
  }
  return ab / std::sqrt(aa * bb);
}

std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::ifstream file(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(file, line);) {
    std::stringstream fields(line);
    rows.emplace_back();
    for (std::string field; std::getline(fields, field, ',');) rows.back().push_back(field);
  }
  return rows;
}

// maps.csv is written in shortest round-trip precision, so a reader recomputes correlations.csv from it:
// the mirror-symmetric density's near-ties stay apart as they were when the correlations were computed.
TEST_F(DexterityCliTest, SpearmanFromMapsCsvEqualsCorrelationsCsv) {
  const std::string out = (dir_ / "out").string();
  const std::string config =
      Config("{step: 0.1, half_width: 1.4}", "16",
             "[density, reachability, branches, manipulability, inverse_condition, manipulability_branch]");
  const Outcome outcome = RunWsd("run " + Write("maps.yaml", config) + " --out " + out, false);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto maps = ReadCsv(out + "/maps.csv");
  ASSERT_GT(maps.size(), 2u);
  const std::vector<std::string>& header = maps.front();
  const size_t branches = std::find(header.begin(), header.end(), "branches") - header.begin();
  ASSERT_LT(branches, header.size());
  std::map<std::string, std::vector<double>> reachable;  // each measure over the points with branches >= 1
  for (size_t row = 1; row < maps.size(); ++row) {
    if (std::stod(maps[row][branches]) < 1.0) continue;
    for (size_t column = 2; column < header.size(); ++column)
      reachable[header[column]].push_back(std::stod(maps[row][column]));
  }
  const auto correlations = ReadCsv(out + "/correlations.csv");
  ASSERT_EQ(correlations.front(), (std::vector<std::string>{"measure_a", "measure_b", "spearman", "points"}));
  ASSERT_EQ(correlations.size(), 1u + 6u * 5u / 2u);
  for (size_t row = 1; row < correlations.size(); ++row) {
    const std::vector<std::string>& r = correlations[row];
    SCOPED_TRACE(r[0] + " vs " + r[1]);
    EXPECT_EQ(std::stoul(r[3]), reachable.at(r[0]).size());
    const long double expected = Spearman(reachable.at(r[0]), reachable.at(r[1]));
    if (r[2] == "nan" || r[2] == "-nan") {
      EXPECT_FALSE(std::isfinite(static_cast<double>(expected)));
    } else {
      EXPECT_NEAR(std::stod(r[2]), static_cast<double>(expected), 1e-9);
    }
  }
}

TEST_F(DexterityCliTest, SmallMapRunWritesEveryOutput) {
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("run " + Write("maps.yaml", Config()) + " --out " + out, false);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("density"), std::string::npos) << outcome.output;
  for (const char* file :
       {"/maps.csv", "/correlations.csv", "/disagreements.csv", "/rows.csv", "/summary.json", "/meta.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out + file)) << file;
  }
  std::ifstream maps(out + "/maps.csv");
  std::string line;
  std::getline(maps, line);
  EXPECT_EQ(line, "x,y,density,density_mc,reachability,manipulability");
  int rows = 0, reachable = 0;
  while (std::getline(maps, line)) {
    std::stringstream fields(line);
    std::vector<double> values;
    for (std::string field; std::getline(fields, field, ',');) values.push_back(std::stod(field));
    ASSERT_EQ(values.size(), 6u);
    for (int column = 2; column <= 4; ++column) {
      EXPECT_GE(values[column], 0.0);
      EXPECT_LE(values[column], 1.0);
    }
    reachable += values[4] > 0.0 ? 1 : 0;
    ++rows;
  }
  EXPECT_EQ(rows, 15 * 15);
  EXPECT_GT(reachable, 50);
}

// The maps kind on the run-list engine: the maps of row blocks, of three shards merged, and of a run
// killed inside a row write and resumed are the maps of one unsharded run, file for file (summary.json
// apart from its times and thread count).
class DexterityMapsEngineTest : public DexterityCliTest {
 protected:
  std::string MapsConfig(int row_blocks) const {
    return Config("{step: 0.2, half_width: 1.4}", "16",
                  "[density, density_mc, reachability, branches, manipulability, inverse_condition, "
                  "manipulability_branch, inverse_condition_branch]") +
           "row_blocks: " + std::to_string(row_blocks) + "\n";
  }
  std::string Run(const std::string& config_name, int row_blocks, const std::string& out, const std::string& flags = "",
                  int expected_exit = 0) const {
    const std::string config = Write(config_name, MapsConfig(row_blocks));
    const Outcome outcome = RunWsd("run " + config + " " + flags + " --out " + out, false);
    EXPECT_EQ(outcome.exit_code, expected_exit) << outcome.output;
    return config;
  }
  static void ExpectSameMaps(const std::string& expected, const std::string& actual) {
    for (const char* file : {"/maps.csv", "/correlations.csv", "/disagreements.csv"}) {
      ASSERT_TRUE(std::filesystem::exists(actual + file)) << actual << file;
      EXPECT_EQ(wsd::cli_test::FileText(actual + file), wsd::cli_test::FileText(expected + file)) << actual << file;
    }
    nlohmann::json a = nlohmann::json::parse(wsd::cli_test::FileText(expected + "/summary.json"));
    nlohmann::json b = nlohmann::json::parse(wsd::cli_test::FileText(actual + "/summary.json"));
    for (nlohmann::json* summary : {&a, &b}) {
      summary->erase("seconds");
      summary->erase("threads");
      summary->erase("config");
    }
    EXPECT_EQ(a, b) << actual;
  }
};

TEST_F(DexterityMapsEngineTest, RowBlocksShardsAndMergeGiveTheMapsOfOneRun) {
  const std::string whole = (dir_ / "whole").string(), blocks = (dir_ / "blocks").string();
  Run("whole.yaml", 1, whole);
  const std::string config = Run("blocks.yaml", 3, blocks);
  ExpectSameMaps(whole, blocks);
  // 3 task-orientation blocks, 3 reachability blocks, density, density_mc.
  const Outcome listed = RunWsd("run " + config + " --list", false);
  ASSERT_EQ(listed.exit_code, 0) << listed.output;
  EXPECT_NE(listed.output.find("# 8 runs"), std::string::npos) << listed.output;
  std::string shards;
  for (int k = 0; k < 3; ++k) {
    const std::string out = (dir_ / ("shard" + std::to_string(k))).string();
    const Outcome outcome = RunWsd("run " + config + " --shard " + std::to_string(k) + "/3 --out " + out, false);
    ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
    EXPECT_FALSE(std::filesystem::exists(out + "/maps.csv"));  // a shard holds part of the runs only
    shards += " " + out;
  }
  const std::string merged = (dir_ / "merged").string();
  const Outcome outcome = RunWsd("merge " + merged + shards, false);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  ExpectSameMaps(whole, merged);
}

TEST_F(DexterityMapsEngineTest, KilledInsideARowWriteThenResumedGivesTheMapsOfOneRun) {
  const std::string whole = (dir_ / "whole").string();
  const std::string config = Run("whole.yaml", 3, whole);
  for (int record : {2, 5, 9}) {  // the first run's row, a middle one, the last
    const std::string out = (dir_ / ("torn" + std::to_string(record))).string();
    const Outcome killed =
        wsd::cli_test::RunShell("WSD_TEST_TEAR_RECORD=" + std::to_string(record) + " " + std::string(WSD_BINARY) +
                                " run " + config + " --out " + out + " 2>&1");
    EXPECT_EQ(killed.exit_code, 128 + SIGKILL) << killed.output;
    EXPECT_FALSE(std::filesystem::exists(out + "/maps.csv"));
    const Outcome resumed = RunWsd("run " + config + " --resume " + out, false);
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    ExpectSameMaps(whole, out);
  }
}

// A complete folder that lost a run's map: resume redoes that run (and the first run, when
// maps_plan.json is lost) and the maps are those of the whole run again; every later resume is a
// no-op. Merge of such a folder fails and writes nothing: no OUT, no `complete: true`.
TEST_F(DexterityMapsEngineTest, ResumeRedoesARunWhoseMapIsLostAndMergeOfItWritesNothing) {
  const std::string whole = (dir_ / "whole").string(), damaged = (dir_ / "damaged").string();
  Run("whole.yaml", 3, whole);
  const std::string config = Run("damaged.yaml", 3, damaged);
  std::filesystem::remove(damaged + "/map_4.csv");
  std::filesystem::remove(damaged + "/maps.csv");
  const std::string merged = (dir_ / "merged").string();
  const Outcome merge = RunWsd("merge " + merged + " " + damaged);
  EXPECT_EQ(merge.exit_code, 2) << merge.output;
  EXPECT_NE(merge.output.find("map_4.csv"), std::string::npos) << merge.output;
  EXPECT_FALSE(std::filesystem::exists(merged));
  const Outcome resumed = RunWsd("run " + config + " --resume " + damaged);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("run 4: its file"), std::string::npos) << resumed.output;
  ExpectSameMaps(whole, damaged);
  std::istringstream rows(wsd::cli_test::FileText(damaged + "/rows.csv"));
  std::string line;
  std::getline(rows, line);
  for (int run = 0; std::getline(rows, line); ++run) EXPECT_EQ(line.substr(0, line.find(',')), std::to_string(run));
  std::filesystem::remove(damaged + "/maps_plan.json");
  ASSERT_EQ(RunWsd("run " + config + " --resume " + damaged, false).exit_code, 0);
  ExpectSameMaps(whole, damaged);
  const Outcome again = RunWsd("run " + config + " --resume " + damaged);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find("is missing"), std::string::npos) << again.output;
}

TEST_F(DexterityMapsEngineTest, SweepAxesAndBadRowBlocksAreRefused) {
  ExpectBadInput(MapsConfig(1) + "sweep: {orientations: [8, 16]}\n", {"sweep", "one experiment per folder"});
  ExpectBadInput(MapsConfig(0), {"row_blocks", "0"});
  ExpectBadInput(MapsConfig(16), {"row_blocks", "16", "15 rows"});
}

}  // namespace
