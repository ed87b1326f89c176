// `wsd plan` and `wsd run` on plan experiments: bad input (including resource bounds and unsafe
// planner names) is exit code 2 with one line naming the file, key and value and no output folder;
// an unreached goal is a status; rows.csv holds one row per planner × seed, and shards merge into
// the rows of the whole run.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"

namespace {

using Row = std::map<std::string, std::string>;

// The records of a rows.csv as column → value maps (quoted fields as records.h writes them).
std::vector<Row> ReadRows(const std::string& path) {
  std::ifstream file(path);
  std::vector<std::string> header;
  std::vector<Row> rows;
  for (std::string line; std::getline(file, line);) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '"') {
        if (quoted && i + 1 < line.size() && line[i + 1] == '"')
          fields.back() += line[++i];
        else
          quoted = !quoted;
      } else if (line[i] == ',' && !quoted) {
        fields.emplace_back();
      } else {
        fields.back() += line[i];
      }
    }
    if (header.empty()) {
      header = fields;
      continue;
    }
    EXPECT_EQ(fields.size(), header.size()) << line;
    Row row;
    for (size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

using wsd::cli_test::CliFixture;
using wsd::cli_test::Outcome;
using wsd::cli_test::RunWsd;

// A small PASS-like task: uniform density (no fit), few iterations.
std::string Config(const std::string& obstacles = "[{type: disc, center: [0.0, 0.0], radius: 0.30}]",
                   const std::string& goal = "{center: [1.28, 0.17], radius: 0.1}",
                   const std::string& objectives = "[{name: j1}, {name: j2, gamma: 0.3}]", int iterations = 300) {
  return "kind: plan\nrobot: ur10e\ndensity: {method: uniform}\n"
         "task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225], goal: " +
         goal +
         "}\n"
         "scene: {obstacles: " +
         obstacles + "}\nobjectives: " + objectives +
         "\n"
         "budget: {iterations: " +
         std::to_string(iterations) +
         "}\nsteering: {range: 0.1, goal_bias: 0.05}\nseeds: [1]\n"
         "trajectory: {simulate: false}\n";
}

class PlanCommandTest : public CliFixture {
 protected:
  PlanCommandTest() : CliFixture("wsd_plan_") {}
  std::string WriteConfig(const std::string& text) const { return Write("plan.yaml", text); }
  // The one-line error also names the config file, and no output folder is left.
  void ExpectBadInput(const std::string& config, const std::vector<std::string>& fragments) const {
    const std::string path = WriteConfig(config);
    const std::string out = (dir_ / "out").string();
    const Outcome outcome = CliFixture::ExpectBadInput("plan --config " + path + " --out " + out, fragments);
    EXPECT_NE(outcome.output.find(path), std::string::npos) << outcome.output;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
};

TEST_F(PlanCommandTest, StartInCollision) {
  ExpectBadInput(Config("[{type: disc, center: [-1.28, -0.17], radius: 0.05}]"), {"start_joints_deg", "obstacle"});
}

TEST_F(PlanCommandTest, TheFilesOfASweptPlanAreNamedByItsPoint) {
  // Two scenes: each point's path, summary and density plane are its own, none overwritten.
  const std::string config =
      WriteConfig(Config("[]", "{center: [1.28, 0.17], radius: 0.1}", "[{name: j1}]", 300) +
                  "sweep:\n  scene:\n    - {name: empty, obstacles: []}\n"
                  "    - {name: disc, obstacles: [{type: disc, center: [0.0, 0.0], radius: 0.3}]}\n");
  const std::string out = (dir_ / "swept").string();
  const Outcome outcome = RunWsd("run " + config + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_EQ(ReadRows(out + "/rows.csv").size(), 2u);
  for (const std::string& point : {std::string("point0"), std::string("point1")}) {
    for (const std::string& file : {"summary_" + point + ".json", "density_plane_" + point + ".csv",
                                    "path_" + point + "_j1_1.csv", "tree_" + point + "_j1_1.csv"})
      EXPECT_TRUE(std::filesystem::exists(out + "/" + file)) << file;
  }
  EXPECT_FALSE(std::filesystem::exists(out + "/summary.json"));
  EXPECT_NE(wsd::cli_test::FileText(out + "/summary_point0.json"),
            wsd::cli_test::FileText(out + "/summary_point1.json"));  // the scenes differ
}

TEST_F(PlanCommandTest, GoalWithNoReachablePoint) {
  ExpectBadInput(Config("[]", "{center: [3.0, 0.0], radius: 0.1}"), {"task.goal", "reachable"});
}

TEST_F(PlanCommandTest, GammaOutsideTheUnitInterval) {
  ExpectBadInput(Config("[]", "{center: [1.28, 0.17], radius: 0.1}", "[{name: j2, gamma: 1.5}]"),
                 {"objectives[0].gamma", "1.5", "0 to 1"});
}

TEST_F(PlanCommandTest, UnknownObjective) {
  ExpectBadInput(Config("[]", "{center: [1.28, 0.17], radius: 0.1}", "[{name: j3}]"),
                 {"objectives[0].name", "j3", "j1, j2, jm, jr"});
}

TEST_F(PlanCommandTest, UnknownObstacleType) {
  ExpectBadInput(Config("[{type: cone, center: [0.5, 0.5]}]"), {"obstacles[0].type", "cone", "box, disc"});
}

TEST_F(PlanCommandTest, UnreachedGoalIsAStatusNotAnError) {
  const std::string out = (dir_ / "out").string();
  const Outcome outcome =
      RunWsd("plan --config " + WriteConfig(Config("[]", "{center: [1.28, 0.17], radius: 0.1}", "[{name: j1}]", 5)) +
             " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const std::vector<Row> rows = ReadRows(out + "/rows.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("status"), "unreached");
  EXPECT_EQ(rows[0].at("reached"), "0");
  EXPECT_EQ(rows[0].at("iterations"), "5");
  EXPECT_TRUE(std::filesystem::exists(out + "/meta.json"));
}

// Replaces the first `from` in `text` by `to`.
std::string Edit(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// A density field the objectives cannot weigh is a failed run that says so, not "ok" with a
// density plane of ones or a J2 of 1e301: a mixture whose mean is 1e308 (log p = -inf on the whole
// plane) and one whose covariance is 1e-300 (p / p_max underflows off one point).
TEST_F(PlanCommandTest, ADegenerateDensityFieldFailsTheRunSayingSo) {
  const std::map<std::string, std::string> mixtures = {
      {"far.json", R"({"dim": 3, "components": [{"weight": 1, "mean": [1e308, 0, 0.4452],
        "covariance": [[0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]}]})"},
      {"narrow.json", R"({"dim": 3, "components": [{"weight": 1, "mean": [1.0, 0.5, 0.4452],
        "covariance": [[1e-300, 0, 0], [0, 1e-300, 0], [0, 0, 1e-300]]}]})"}};
  for (const auto& [file, text] : mixtures) {
    const std::string mixture = Write(file, text);
    const std::string config =
        WriteConfig(Edit(Config("[]", "{center: [1.28, 0.17], radius: 0.1}", "[{name: j2, gamma: 0.5}]", 20),
                         "{method: uniform}", "{method: mixture-file, file: " + mixture + "}"));
    const std::string out = (dir_ / ("out_" + file)).string();
    const Outcome outcome = RunWsd("plan --config " + config + " --out " + out);
    EXPECT_EQ(outcome.exit_code, 1) << outcome.output;
    const std::vector<Row> rows = ReadRows(out + "/rows.csv");
    ASSERT_EQ(rows.size(), 1u) << file;
    EXPECT_EQ(rows[0].at("status"), "failed") << file;
    EXPECT_NE(rows[0].at("error").find("degenerate density"), std::string::npos) << rows[0].at("error");
  }
}

// A plan's relative density.file is found beside its config, as a relative robot file is, from
// any working folder.
TEST_F(PlanCommandTest, ARelativeDensityFileResolvesAgainstTheConfigsFolder) {
  std::filesystem::create_directories(dir_ / "experiment");
  std::filesystem::create_directories(dir_ / "elsewhere");
  Write("experiment/mixture.json", R"({"dim": 3, "components": [{"weight": 1, "mean": [1.0, 0.5, 0.4452],
        "covariance": [[0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]}]})");
  const std::string config =
      Write("experiment/plan.yaml", Edit(Config("[]", "{center: [1.28, 0.17], radius: 0.1}", "[{name: j1}]", 20),
                                         "{method: uniform}", "{method: mixture-file, file: mixture.json}"));
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = wsd::cli_test::RunShell("cd " + (dir_ / "elsewhere").string() + " && " + WSD_BINARY +
                                                  " plan --config " + config + " --out " + out + " 2>&1");
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
}

TEST_F(PlanCommandTest, ResourceBoundsAreRefusedUpFront) {
  ExpectBadInput(Edit(Config(), "iterations: 300", "iterations: 1e9"),
                 {"budget.iterations", "1e9", "estimated", "limit", "--max-memory or limits.memory"});
  ExpectBadInput(Edit(Config(), "range: 0.1", "range: 1e-300"), {"steering.range", "1e-300", "estimated", "limit"});
  ExpectBadInput(Edit(Config(), "radius: 0.1}}", "radius: 0.1}, resolution: 1e-9}"),
                 {"task.resolution", "1e-9", "estimated", "limit"});
  ExpectBadInput(Edit(Config(), "simulate: false", "rate_hz: 1e9"),
                 {"trajectory.rate_hz", "1e9", "estimated", "limit"});
  ExpectBadInput(Edit(Config(), "iterations: 300", "iterations: 300, time_s: -1"), {"budget.time_s", "-1"});
}

// The old dialect: one line naming the new key, exit 2.
TEST_F(PlanCommandTest, OldKeysNameTheirNewOnes) {
  const std::string objectives = "objectives: [{name: j1}, {name: j2, gamma: 0.3}]";
  ExpectBadInput(Edit(Config(), objectives, "planners: [{name: j1, cost: j1}, {name: j2, cost: j2, gamma: 0.3}]"),
                 {"planners[0].cost", "is an objective; use objectives:"});
  ExpectBadInput(Edit(Config(), "budget: {iterations: 300}", "rrtstar: {iterations: 300}"),
                 {"rrtstar", "budget:", "steering:"});
  ExpectBadInput(Edit(Config(), "seeds: [1]", "seeds: [1]\nplanner: rrt-star"), {"planner", "use planners:"});
  ExpectBadInput(
      Edit(Config(), "seeds: [1]", "seeds: [1]\nplanners: [{name: bit-star, params: {samples_per_batch: 5}}]"),
      {"planners[0].params", "the entry's own keys"});
  ExpectBadInput(Edit(Config(), "{name: j2, gamma: 0.3}", "{name: j2-node, cost: j2, gamma: 0.3}"),
                 {"objectives[1].cost", "{name: j2"});
}

TEST_F(PlanCommandTest, UnknownPlannersAndParametersAreRefusedListingTheValidOnes) {
  auto with_planners = [](const std::string& planners) {
    return Edit(Config(), "seeds: [1]", "seeds: [1]\nplanners: " + planners);
  };
  ExpectBadInput(with_planners("[rrt-star, rrt-starr]"),
                 {"planners[1]", "rrt-starr", "unknown planner", "bit-star", "ait-star"});
  ExpectBadInput(with_planners("[{name: bit-star, batch: 5}]"),
                 {"planners[0].batch", "samples_per_batch", "rewire_factor"});
  ExpectBadInput(with_planners("[{name: rrt-star, range: fast}]"), {"planners[0].range", "fast", "refuses"});
  // Numbers outside the domain OMPL's range suggestion gives (its lower end; [0, 1] for a fraction).
  ExpectBadInput(with_planners("[{name: rrt-star, goal_bias: 2}]"), {"planners[0].goal_bias", "2", "[0, 1]"});
  ExpectBadInput(with_planners("[{name: rrt-star, rewire_factor: -1}]"),
                 {"planners[0].rewire_factor", "-1", "at least 1"});
  ExpectBadInput(with_planners("[{name: bit-star, samples_per_batch: 0}]"),
                 {"planners[0].samples_per_batch", "0", "at least 1"});
  ExpectBadInput(Edit(Config(), "iterations: 300", "iterations: 300, anytime_s: [1, 0.5]"),
                 {"budget.anytime_s[1]", "increasing"});
}

TEST_F(PlanCommandTest, PlannersByNameWriteAnytimeColumnsAndUnsupportedRows) {
  const std::string out = (dir_ / "out").string();
  // Objectives x planners: j1 and j2 (node form), each with BIT* and Lazy PRM*, in that order.
  const std::string config =
      Edit(Edit(Config(), "seeds: [1]",
                "seeds: [1]\nplanners: [{name: bit-star, stop_on_each_solution_improvement: 1}, lazy-prm-star]"),
           "iterations: 300", "iterations: 300, anytime_s: [0.001, 30]");
  const Outcome outcome = RunWsd("run " + WriteConfig(config) + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const std::vector<Row> rows = ReadRows(out + "/rows.csv");
  ASSERT_EQ(rows.size(), 4u);
  std::vector<std::string> cases;
  for (const Row& row : rows) cases.push_back(row.at("objective") + " / " + row.at("planner"));
  EXPECT_EQ(cases,
            (std::vector<std::string>{"j1 / bit-star stop_on_each_solution_improvement=1", "j1 / lazy-prm-star",
                                      "j2 / bit-star stop_on_each_solution_improvement=1", "j2 / lazy-prm-star"}));
  EXPECT_EQ(rows[0].at("status"), "ok");
  // The curve ends at the cost of the returned path.
  EXPECT_NEAR(std::stod(rows[0].at("cost_at_30s")), std::stod(rows[0].at("cost")),
              1e-9 * std::stod(rows[0].at("cost")));
  EXPECT_FALSE(rows[0].at("first_solution_time_s").empty());
  // With several planners the files name the planner too.
  EXPECT_TRUE(std::filesystem::exists(out + "/path_j1_bit-star_1.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/costs_j2_bit-star_1.csv"));
  EXPECT_EQ(rows[3].at("status"), "unsupported");  // a roadmap cannot serve the directed j2 node form
  EXPECT_NE(rows[3].at("error").find("undirected"), std::string::npos) << rows[3].at("error");
}

TEST_F(PlanCommandTest, PlannerFromTheCommandLine) {
  const std::string config = WriteConfig(Config());
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("plan --config " + config +
                                 " --planner bit-star --params "
                                 "stop_on_each_solution_improvement=1,samples_per_batch=50 --out " +
                                 out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  for (const Row& row : ReadRows(out + "/rows.csv")) {
    EXPECT_EQ(row.at("planner"), "bit-star samples_per_batch=50 stop_on_each_solution_improvement=1");
    EXPECT_EQ(row.at("status"), "ok");
  }
  for (const auto& [flags, fragments] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"--planner bit-starr", {"--planner", "bit-starr", "ait-star"}},
           {"--planner bit-star --params samples=5", {"--params samples", "samples_per_batch"}},
           {"--planner bit-star --params samples_per_batch", {"--params", "KEY=VALUE"}},
           {"--params range=1", {"--params", "needs --planner"}}}) {
    CliFixture::ExpectBadInput("plan --config " + config + " " + flags + " --out " + out + "2", fragments);
    EXPECT_FALSE(std::filesystem::exists(out + "2")) << flags;
  }
}

TEST_F(PlanCommandTest, GeneratedScenesAreDrawnOnThePlaneAndBadOnesRefused) {
  const std::string generated = "scene: {name: random-7, generate: {seed: 7, boxes: 2, discs: 3}}";
  const std::string config =
      Edit(Config(), "scene: {obstacles: [{type: disc, center: [0.0, 0.0], radius: 0.30}]}", generated);
  const std::string out = (dir_ / "generated").string();
  const Outcome outcome = RunWsd("run " + WriteConfig(config) + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  std::ifstream file(out + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(file);
  ASSERT_EQ(summary["scene"]["obstacles"].size(), 5u);
  EXPECT_EQ(summary["scene"]["obstacles"][0]["type"], "box");
  EXPECT_EQ(summary["scene"]["obstacles"][4]["type"], "disc");
  for (const Row& row : ReadRows(out + "/rows.csv")) EXPECT_EQ(row.at("scene"), "random-7");
  ExpectBadInput(Edit(config, "seed: 7", "seed: -7"), {"scene.generate.seed", "-7", "non-negative"});
  ExpectBadInput(Edit(config, "boxes: 2", "boxes: 2, cubes: 1"), {"scene.generate.cubes"});
  ExpectBadInput(Edit(config, "discs: 3}", "discs: 400, min_size: 0.6, max_size: 0.6, max_attempts: 2}"),
                 {"scene.generate", "free and connected"});
}

TEST_F(PlanCommandTest, RaisedMemoryLimitAdmitsTheTree) {
  // 3e6 iterations need ~6.1 GB by the estimate: refused by the default limit (4 GiB), admitted with
  // the config's limits.memory or --max-memory (and then stopped by the time budget long before the
  // iteration count).
  const std::string big = Edit(Config(), "iterations: 300", "iterations: 3000000, time_s: 0.2");
  ExpectBadInput(big, {"budget.iterations", "3000000"});
  ExpectBadInput(big + "limits: {memory: 5G}\n", {"budget.iterations", "3000000"});
  ExpectBadInput(big + "limits: {memory_gb: 8}\n", {"limits.memory_gb", "unknown key"});
  const std::string flagged = (dir_ / "flagged").string();
  ASSERT_EQ(RunWsd("plan --config " + WriteConfig(big) + " --max-memory 8G --out " + flagged).exit_code, 0);
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("plan --config " + WriteConfig(big + "limits: {memory: 8G}\n") + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  std::ifstream rows(out + "/rows.csv");
  std::string header, row;
  std::getline(rows, header);
  while (std::getline(rows, row)) EXPECT_NE(row.find(",time_s,"), std::string::npos) << row;
}

// An objective's label names its files, so two cases may not share one.
TEST_F(PlanCommandTest, ObjectiveLabelsAreUnique) {
  ExpectBadInput(Config("[]", "{center: [1.28, 0.17], radius: 0.1}", "[{name: j2}, {name: j2, gamma: [0.5, 0.3]}]"),
                 {"objectives[1].name", "j2", "already in the list"});
}

TEST_F(PlanCommandTest, RowsHoldOnePlannerAndSeedEach) {
  const std::string out = (dir_ / "out").string();
  const Outcome outcome =
      RunWsd("plan --config " + WriteConfig(Edit(Config(), "seeds: [1]", "seeds: [4, 9]")) + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  std::ifstream file(out + "/rows.csv");
  std::string header;
  std::getline(file, header);
  EXPECT_EQ(header.rfind("run,run_key,objective,gamma,form,planner,seed,reached,stopped_by,J1,", 0), 0u) << header;
  std::vector<std::string> keys;
  for (const Row& row : ReadRows(out + "/rows.csv")) {
    keys.push_back(row.at("objective") + "/" + row.at("seed"));
    EXPECT_EQ(row.at("planner"), "rrt-star");
    EXPECT_EQ(row.at("status") + " " + row.at("reached") + " " + row.at("stopped_by"), "ok 1 iterations");
    EXPECT_EQ(row.at("iterations"), "300");
    EXPECT_TRUE(std::filesystem::exists(out + "/path_" + row.at("objective") + "_" + row.at("seed") + ".csv"));
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"j1/4", "j1/9", "j2/4", "j2/9"}));
}

// Shards of the run list merge into the rows of the whole run (apart from timings) and the same
// summary.json, path and density files.
TEST_F(PlanCommandTest, ShardsMergeIntoTheWholeRun) {
  const std::string config = WriteConfig(Edit(Config(), "seeds: [1]", "seeds: [4, 9, 11]"));
  const std::string whole = (dir_ / "whole").string(), merged = (dir_ / "merged").string();
  const Outcome listing = RunWsd("run " + config + " --list --shard 1/2");
  ASSERT_EQ(listing.exit_code, 0) << listing.output;
  EXPECT_NE(listing.output.find("# 3 of 6 runs (shard 1/2)"), std::string::npos) << listing.output;
  ASSERT_EQ(RunWsd("run " + config + " --out " + whole).exit_code, 0);
  std::string shards;
  for (int k = 0; k < 2; ++k) {
    const std::string dir = (dir_ / ("shard" + std::to_string(k))).string();
    const Outcome shard = RunWsd("run " + config + " --shard " + std::to_string(k) + "/2 --out " + dir);
    ASSERT_EQ(shard.exit_code, 0) << shard.output;
    shards += " " + dir;
  }
  const Outcome merge = RunWsd("merge " + merged + shards);
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  std::vector<Row> expected = ReadRows(whole + "/rows.csv"), actual = ReadRows(merged + "/rows.csv");
  ASSERT_EQ(actual.size(), 6u);
  // Timings aside: the anytime curve keeps its costs, not its times.
  for (std::vector<Row>* rows : {&expected, &actual}) {
    for (Row& row : *rows) {
      for (const char* timing : {"planning_time_s", "setup_time_s", "first_solution_time_s", "memory_mb"})
        row.erase(timing);
      std::string costs;
      for (size_t colon = row["anytime"].find(':'); colon != std::string::npos;
           colon = row["anytime"].find(':', colon + 1))
        costs += row["anytime"].substr(colon + 1, row["anytime"].find(';', colon) - colon - 1) + ";";
      EXPECT_FALSE(costs.empty());
      row["anytime"] = costs;
    }
  }
  EXPECT_EQ(actual, expected);
  for (const char* file : {"/summary.json", "/density_plane.csv", "/path_j2_11.csv", "/tree_j1_4.csv"}) {
    std::ifstream a(whole + file), b(merged + file);
    const std::string left((std::istreambuf_iterator<char>(a)), {}), right((std::istreambuf_iterator<char>(b)), {});
    EXPECT_FALSE(left.empty()) << file;
    EXPECT_EQ(left, right) << file;
  }
}

TEST_F(PlanCommandTest, RunDispatchesPlanExperiments) {
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("run " + WriteConfig(Config()) + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  for (const char* file : {"/rows.csv", "/summary.json", "/meta.json", "/path_j1_1.csv", "/tree_j2_1.csv",
                           "/costs_j2_1.csv", "/density_plane.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(out + file)) << file;
  }
}

}  // namespace
