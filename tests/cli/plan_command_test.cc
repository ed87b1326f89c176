// `wsd plan` and `wsd run` on plan experiments: bad input is exit code 2 with one line naming the
// file, key and value and no output folder; an unreached goal is a status in summary.json.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

struct Outcome {
  int exit_code;
  std::string output;  // stdout and stderr together
};

Outcome RunWsd(const std::string& arguments) {
  const std::string command = std::string(WSD_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), output};
}

// A small PASS-like task: uniform density (no fit), few iterations.
std::string Config(const std::string& obstacles = "[{type: disc, center: [0.0, 0.0], radius: 0.30}]",
                   const std::string& goal = "{center: [1.28, 0.17], radius: 0.1}",
                   const std::string& planners = "[{name: j1, cost: j1}, {name: j2, cost: j2, gamma: 0.3}]",
                   int iterations = 300) {
  return "kind: plan\nrobot: ur10e\ndensity: {method: uniform}\n"
         "task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225], goal: " + goal + "}\n"
         "scene: {obstacles: " + obstacles + "}\nplanners: " + planners + "\n"
         "rrtstar: {iterations: " + std::to_string(iterations) + ", range: 0.1, goal_bias: 0.05}\nseeds: [1]\n"
         "trajectory: {simulate: false}\n";
}

class PlanCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("wsd_plan_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& text) {
    const std::string path = (dir_ / "plan.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
  void ExpectBadInput(const std::string& config, const std::vector<std::string>& fragments) {
    const std::string path = Write(config);
    const std::string out = (dir_ / "out").string();
    const Outcome outcome = RunWsd("plan --config " + path + " --out " + out);
    EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
    EXPECT_EQ(std::count(outcome.output.begin(), outcome.output.end(), '\n'), 1) << outcome.output;
    for (const std::string& fragment : fragments) {
      EXPECT_NE(outcome.output.find(fragment), std::string::npos) << "missing '" << fragment << "' in: " << outcome.output;
    }
    EXPECT_NE(outcome.output.find(path), std::string::npos) << outcome.output;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  std::filesystem::path dir_;
};

TEST_F(PlanCommandTest, StartInCollision) {
  ExpectBadInput(Config("[{type: disc, center: [-1.28, -0.17], radius: 0.05}]"), {"start_joints_deg", "obstacle"});
}

TEST_F(PlanCommandTest, GoalWithNoReachablePoint) {
  ExpectBadInput(Config("[]", "{center: [3.0, 0.0], radius: 0.1}"), {"task.goal", "reachable"});
}

TEST_F(PlanCommandTest, GammaOutsideTheUnitInterval) {
  ExpectBadInput(Config("[]", "{center: [1.28, 0.17], radius: 0.1}", "[{name: j2, cost: j2, gamma: 1.5}]"),
                 {"gamma", "1.5", "[0, 1]"});
}

TEST_F(PlanCommandTest, UnknownCost) {
  ExpectBadInput(Config("[]", "{center: [1.28, 0.17], radius: 0.1}", "[{name: x, cost: j3}]"), {"cost", "j3", "j1, j2"});
}

TEST_F(PlanCommandTest, UnknownObstacleType) {
  ExpectBadInput(Config("[{type: cone, center: [0.5, 0.5]}]"), {"obstacles[0].type", "cone", "box, disc"});
}

TEST_F(PlanCommandTest, UnreachedGoalIsAStatusNotAnError) {
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("plan --config " + Write(Config("[]", "{center: [1.28, 0.17], radius: 0.1}",
                                                                 "[{name: j1, cost: j1}]", 5)) + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  std::ifstream file(out + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(file);
  const auto& run = summary["planners"]["j1"]["runs"][0];
  EXPECT_FALSE(run["reached"].get<bool>());
  EXPECT_EQ(run["iterations"].get<int>(), 5);
  EXPECT_TRUE(std::filesystem::exists(out + "/meta.json"));
}

TEST_F(PlanCommandTest, RunDispatchesPlanExperiments) {
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("run " + Write(Config()) + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  for (const char* file : {"/summary.json", "/meta.json", "/path_j1_1.csv", "/tree_j2_1.csv", "/costs_j2_1.csv",
                           "/density_plane.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(out + file)) << file;
  }
}

}  // namespace
