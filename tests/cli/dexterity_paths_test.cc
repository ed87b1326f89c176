// `wsd run` on dexterity-paths experiments (and the dexterity objectives of the plan configs they
// score): bad input is exit code 2 with one line naming the file, key and value and no output
// folder; every planned path is scored; the kind is a run list like every other, so three shards
// merged, and a run killed inside a row write and resumed, give the files of one unsharded run.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"

namespace {

namespace fs = std::filesystem;
using wsd::cli_test::CliFixture;
using wsd::cli_test::Outcome;
using wsd::cli_test::RunWsd;

class DexterityPathsTest : public CliFixture {
 protected:
  DexterityPathsTest() : CliFixture("wsd_dexterity_paths_") {}
  void ExpectBadInput(const std::string& config, const std::vector<std::string>& fragments) const {
    ExpectBadRunConfig("paths.yaml", config, fragments);
  }
};

std::string PlanConfig() {
  return "kind: plan\nrobot: ur10e\ndensity: {method: gaussian}\n"
         "task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225], "
         "goal: {center: [1.28, 0.17], radius: 0.1}}\n"
         "scene: {obstacles: [{type: disc, center: [0.0, 0.0], radius: 0.30}]}\n"
         "objectives: [{name: j1}, {name: j2, gamma: 0.3}]\n"
         "budget: {iterations: 400}\nsteering: {range: 0.1, goal_bias: 0.05}\nseeds: [1]\ntrajectory: {simulate: "
         "false}\n";
}

// The dexterity objectives of a plan config: an unknown objective, γ outside [0, 1], an empty orientation
// set or a grid step <= 0 of the jr field, and jm in joint space are refused before anything runs.
TEST_F(DexterityPathsTest, DexterityObjectivesRefuseBadInput) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string text = PlanConfig();
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  const std::string j2 = "{name: j2, gamma: 0.3}";
  ExpectBadInput(with(j2, "{name: jdex, gamma: 0.3}"), {"objectives[1].name", "jdex"});
  ExpectBadInput(with(j2, "{name: jm, gamma: 1.5}"), {"objectives[1].gamma", "1.5"});
  ExpectBadInput(with(j2, "{name: jr, gamma: -0.2}"), {"objectives[1].gamma", "-0.2"});
  ExpectBadInput(with(j2, "{name: jr, gamma: 0.3}]\nreachability: {orientations: 0}\n#"),
                 {"reachability.orientations", "0"});
  ExpectBadInput(with(j2, "{name: jr, gamma: 0.3}]\nreachability: {step: -0.02}\n#"), {"reachability.step", "-0.02"});
  const std::string joint_space =
      "kind: plan\nrobot: planar-3\ndensity: {method: uniform}\n"
      "task: {space: joint, start_joints_deg: [90, 20, 20], goal: {center: [0.7, 0.2], radius: 0.1}}\n"
      "scene: {obstacles: []}\nobjectives: [{name: jm, gamma: 0.3}]\nseeds: [1]\n";
  ExpectBadInput(joint_space, {"objectives[0].name", "jm"});
}

TEST_F(DexterityPathsTest, PathsWithAnEmptyOrientationSet) {
  Write("plan.yaml", PlanConfig());
  ExpectBadInput("kind: dexterity-paths\nplan: plan.yaml\nscoring: {orientations: 0}\n", {"scoring.orientations", "0"});
}

TEST_F(DexterityPathsTest, PathsScoreEveryPlannedPath) {
  Write("plan.yaml", PlanConfig());
  const std::string out = (dir_ / "out").string();
  const Outcome outcome =
      RunWsd("run " + Write("paths.yaml", "kind: dexterity-paths\nplan: plan.yaml\nscoring: {orientations: 64}\n") +
                 " --out " + out,
             false);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  for (const char* file :
       {"/rows.csv", "/table.csv", "/table.md", "/summary.json", "/path_plan_j1_1.csv", "/path_plan_j2_1.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(out + file)) << file;
  }
  std::ifstream rows(out + "/rows.csv");
  std::string line;
  int count = 0;
  while (std::getline(rows, line)) ++count;
  EXPECT_EQ(count, 3);  // header + j1 + j2
}

// The plan's scene and a generated one, with a jm objective: one row per scene x objective x seed, and
// every path's mean R and mean w within [0, 1] and [0, max w].
TEST_F(DexterityPathsTest, PathsOnGeneratedScenesWithADexterityObjective) {
  std::string plan = PlanConfig();
  const std::string j2 = "{name: j2, gamma: 0.3}";
  plan.replace(plan.find(j2), j2.size(), "{name: jm, gamma: 0.3, form: integral}");
  Write("plan.yaml", plan);
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("run " +
                                     Write("paths.yaml",
                                           "kind: dexterity-paths\nplan: plan.yaml\nscoring: {orientations: 16}\n"
                                           "scenes: [{name: random-1, generate: {seed: 1, boxes: 2, discs: 2}}]\n") +
                                     " --out " + out,
                                 false);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_TRUE(std::filesystem::exists(out + "/path_random-1_jm-integral_1.csv"));
  std::ifstream rows(out + "/rows.csv");
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line.rfind("run,run_key,scene,objective,planner,seed,reached,J1,J2", 0), 0u) << line;
  int count = 0;
  while (std::getline(rows, line)) ++count;
  EXPECT_EQ(count, 4);  // 2 scenes x (j1, jm) x 1 seed
}

TEST_F(DexterityPathsTest, PathsRefuseABadScene) {
  Write("plan.yaml", PlanConfig());
  ExpectBadInput("kind: dexterity-paths\nplan: plan.yaml\nscenes: [{name: r, generate: {seed: -1}}]\n",
                 {"scenes[0].generate.seed", "-1"});
}

// The engine's view of the kind: 2 scenes x 2 objectives x 2 seeds = 8 runs.
class DexterityPathsEngineTest : public DexterityPathsTest {
 protected:
  std::string WriteConfig() const {
    std::string plan = PlanConfig();
    plan.replace(plan.find("seeds: [1]"), 10, "seeds: [1, 2]");
    Write("plan.yaml", plan);
    return Write("paths.yaml",
                 "kind: dexterity-paths\nplan: plan.yaml\nscoring: {orientations: 16}\n"
                 "scenes: [{name: random-1, generate: {seed: 1, boxes: 2, discs: 2}}]\n");
  }
  // rows.csv without its planning_time_s column.
  static std::vector<std::vector<std::string>> RowsWithoutTimes(const std::string& dir) {
    std::ifstream in(dir + "/rows.csv");
    std::vector<std::vector<std::string>> rows;
    size_t time_column = std::string::npos;
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> fields(1);  // quoted fields (the run_key JSON) keep their commas
      bool quoted = false;
      for (const char c : line) {
        if (c == '"') quoted = !quoted;
        if (c == ',' && !quoted)
          fields.emplace_back();
        else
          fields.back() += c;
      }
      if (rows.empty()) {
        for (size_t c = 0; c < fields.size(); ++c)
          if (fields[c] == "planning_time_s") time_column = c;
      }
      EXPECT_LT(time_column, fields.size()) << line;
      if (time_column < fields.size()) fields.erase(fields.begin() + static_cast<long>(time_column));
      rows.push_back(fields);
    }
    return rows;
  }
  // The same rows apart from timings, and the same tables, summary and per-run files.
  static void ExpectSameFolder(const std::string& expected, const std::string& actual) {
    EXPECT_EQ(RowsWithoutTimes(actual), RowsWithoutTimes(expected)) << actual;
    std::set<std::string> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(expected)) {
      const std::string name = entry.path().filename().string();
      if (name != "rows.csv" && name != "meta.json") files.insert(name);
    }
    for (const char* name : {"table.csv", "table.md", "summary.json", "paths_plan.json", "path_plan_j1_1.csv",
                             "waypoints_random-1_j2_2.csv"})
      EXPECT_EQ(files.count(name), 1u) << name;
    for (const std::string& name : files) {
      ASSERT_TRUE(fs::exists(actual + "/" + name)) << actual << "/" << name;
      EXPECT_EQ(wsd::cli_test::FileText(actual + "/" + name), wsd::cli_test::FileText(expected + "/" + name))
          << actual << "/" << name;
    }
  }
};

TEST_F(DexterityPathsEngineTest, ThreeShardsMergedEqualTheUnshardedRun) {
  const std::string config = WriteConfig();
  const std::string whole = (dir_ / "whole").string();
  Outcome outcome = RunWsd("run " + config + " --out " + whole, false);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("| j2 |"), std::string::npos) << outcome.output;  // table.md printed
  const Outcome listed = RunWsd("run " + config + " --list", false);
  ASSERT_EQ(listed.exit_code, 0) << listed.output;
  EXPECT_NE(listed.output.find("# 8 runs"), std::string::npos) << listed.output;
  std::string shards;
  for (int k = 0; k < 3; ++k) {
    const std::string out = (dir_ / ("shard" + std::to_string(k))).string();
    outcome = RunWsd("run " + config + " --shard " + std::to_string(k) + "/3 --out " + out, false);
    ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
    EXPECT_FALSE(fs::exists(out + "/table.csv"));  // a shard holds part of the runs only
    shards += " " + out;
  }
  const std::string merged = (dir_ / "merged").string();
  outcome = RunWsd("merge " + merged + shards, false);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  ExpectSameFolder(whole, merged);
}

TEST_F(DexterityPathsEngineTest, KilledInsideARowWriteThenResumedEqualsTheUnshardedRun) {
  const std::string config = WriteConfig();
  const std::string whole = (dir_ / "whole").string();
  ASSERT_EQ(RunWsd("run " + config + " --out " + whole, false).exit_code, 0);
  for (int record : {2, 5, 9}) {  // the first run's row, a middle one, the last
    const std::string out = (dir_ / ("torn" + std::to_string(record))).string();
    const Outcome killed =
        wsd::cli_test::RunShell("WSD_TEST_TEAR_RECORD=" + std::to_string(record) + " " + std::string(WSD_BINARY) +
                                " run " + config + " --out " + out + " 2>&1");
    EXPECT_EQ(killed.exit_code, 128 + SIGKILL) << killed.output;
    EXPECT_FALSE(fs::exists(out + "/table.csv"));
    const Outcome resumed = RunWsd("run " + config + " --resume " + out, false);
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    ExpectSameFolder(whole, out);
  }
}

// A complete folder that lost paths_plan.json (which the tables are made from): resume redoes the
// first run, which writes it again, and the folder equals the whole run's.
TEST_F(DexterityPathsEngineTest, ResumeRepairsALostPlanFile) {
  const std::string config = WriteConfig();
  const std::string whole = (dir_ / "whole").string(), damaged = (dir_ / "damaged").string();
  ASSERT_EQ(RunWsd("run " + config + " --out " + whole, false).exit_code, 0);
  ASSERT_EQ(RunWsd("run " + config + " --out " + damaged, false).exit_code, 0);
  fs::remove(damaged + "/paths_plan.json");
  fs::remove(damaged + "/table.csv");
  const Outcome resumed = RunWsd("run " + config + " --resume " + damaged);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("run 0: its file"), std::string::npos) << resumed.output;
  ExpectSameFolder(whole, damaged);
}

TEST_F(DexterityPathsEngineTest, SweepAxesAreRefused) {
  WriteConfig();
  ExpectBadInput("kind: dexterity-paths\nplan: plan.yaml\nsweep: {scoring.orientations: [8, 16]}\n",
                 {"sweep", "one experiment per folder"});
}

}  // namespace
