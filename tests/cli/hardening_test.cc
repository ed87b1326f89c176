// Hostile inputs through the real `wsd` binary (docs/limits.md, "Resource guards"): every one ends with exit code 2
// (bad input) or 1 (an I/O fault), exactly one line on stderr, and no results folder or file that
// claims to be complete. Resource guards refuse a run from its estimated cost before any work, so
// each case here returns at once.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_harness.h"

namespace {

using wsd::cli_test::CliFixture;
using wsd::cli_test::Outcome;

// A safety net, not a timing assertion: a regressed guard must fail the test, not hang the suite
// or exhaust the machine. Address space is capped too, except under AddressSanitizer (whose
// shadow memory needs terabytes of it).
#if defined(__SANITIZE_ADDRESS__)
constexpr const char* kBound = "timeout -s KILL 60 ";
#else
constexpr const char* kBound = "ulimit -v 4000000; timeout -s KILL 60 ";
#endif

Outcome RunBounded(const std::string& arguments) {
  const std::string command = std::string(kBound) + WSD_BINARY + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), output};
}

class HardeningTest : public CliFixture {
 protected:
  HardeningTest() : CliFixture("wsd_hardening_") {}

  // The one-line bad-input error (exit 2) with every fragment, from a bounded run.
  Outcome ExpectBadInput(const std::string& arguments, const std::vector<std::string>& fragments) const {
    const Outcome outcome = RunBounded(arguments);
    wsd::cli_test::ExpectOneLineError(outcome, fragments);
    return outcome;
  }

  // `wsd run CONFIG --out DIR` with the text as CONFIG: the one-line error with every fragment,
  // and no output folder.
  void ExpectRunRefused(const std::string& text, const std::vector<std::string>& fragments) {
    const std::string config = Write("experiment.yaml", text);
    const std::string out = (dir_ / "out").string();
    ExpectBadInput("run " + config + " --out " + out, fragments);
    EXPECT_FALSE(std::filesystem::exists(out));
  }

  // A plan config on the PASS task with `extra` appended (YAML keys) and a cheap density.
  static std::string PlanConfig(const std::string& density, const std::string& rrtstar, const std::string& extra = "",
                                const std::string& planners = "[{name: j1, cost: j1}]") {
    return "kind: plan\nrobot: ur10e\ndensity: " + density +
           "\ntask: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225],"
           " goal: {center: [1.28, 0.17], radius: 0.1}}\n"
           "scene: {obstacles: [{type: disc, center: [0, 0], radius: 0.3}]}\nplanners: " + planners +
           "\nrrtstar: " + rrtstar + "\nseeds: [1]\n" + extra;
  }
};

const char* kFlatRobot = "name: flat\nconvention: dh\njoints:\n  - {d: 0.1, a: 0.5}\n  - {a: 0.4}\n";

// --- crash, undefined behaviour, hang or memory blow-up -------------------------------------

TEST_F(HardeningTest, MonteCarloSampleCountAtTheIntegerLimit) {
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --samples 9223372036854775807",
                 {"--samples", "9223372036854775807", "limit"});
}

TEST_F(HardeningTest, MonteCarloSampleCountBeyondTheIntegerLimitIsNotClamped) {
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --samples 99999999999999999999",
                 {"--samples", "99999999999999999999"});
}

TEST_F(HardeningTest, MonteCarloSampleCountOverTheMemoryLimit) {
  ExpectBadInput("moments --robot ur10e --order 4 --backend monte-carlo --samples 1e13",
                 {"--samples", "10000000000000", "memory", "limit", "--max-memory"});
  // Raising the memory limit alone does not let it run: the work limit still refuses it.
  ExpectBadInput("moments --robot ur10e --order 4 --backend monte-carlo --samples 1e13 --max-memory 1T",
                 {"--samples", "operations", "--max-work"});
}

TEST_F(HardeningTest, LimitFlagsAreCheckedAndRaiseTheLimits) {
  ExpectBadInput("moments --robot ur10e --order 2 --max-memory lots", {"--max-memory", "lots"});
  ExpectBadInput("moments --robot ur10e --order 2 --max-work 1e9 --max-work 1e10", {"--max-work", "twice"});
  // 1e8 samples fit the defaults; a 1 MB memory limit refuses them, naming the limit.
  ExpectBadInput("moments --robot planar-2 --order 2 --backend monte-carlo --samples 1e9 --max-memory 1M",
                 {"--samples", "1000000000", "1.05 MB", "--max-memory"});
  const Outcome ok = RunBounded("moments --robot planar-2 --order 1 --backend monte-carlo --samples 1000 --max-memory 1M");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST_F(HardeningTest, RepetitionsThatOverflowTheRunCount) {
  ExpectRunRefused("kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\nrepetitions: 9000000000000000000\n",
                   {"repetitions", "9000000000000000000", "operations", "--max-work"});
}

TEST_F(HardeningTest, RepetitionsThatWouldRunForEver) {
  ExpectRunRefused("kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\nrepetitions: 1e11\n",
                   {"repetitions", "100000000000", "operations"});
}

TEST_F(HardeningTest, JointLimitsThatRoundToZeroWidth) {
  const std::string robot =
      Write("arm.yaml", "name: arm\nconvention: planar\njoints:\n  - {length: 1, limits: [0, 5e-324]}\n");
  ExpectBadInput("moments --robot " + robot + " --order 2", {robot, "joints[0].limits"});
}

TEST_F(HardeningTest, HistogramOnlyDensitySweepOnAFlatRobot) {
  Write("flat.yaml", kFlatRobot);
  ExpectRunRefused("kind: density\nrobots: [flat.yaml]\nreference_samples: 1000\nhistogram: {cells: [4], samples: [1000]}\n",
                   {"histogram", "flat", "degenerate"});
}

TEST_F(HardeningTest, YamlAliasBombIsNotExpanded) {
  std::string bomb = "description:\n  a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (char level = 'b'; level <= 'i'; ++level) {
    const char previous = static_cast<char>(level - 1);
    std::string list = "[";
    for (int i = 0; i < 9; ++i) list += std::string(i ? ", " : "") + "*" + previous;
    bomb += std::string("  ") + level + ": &" + level + " " + list + "]\n";
  }
  ExpectRunRefused("kind: moments\n" + bomb + "robots: [planar-2]\norders: [2]\nbackends: [exact]\n", {"description"});
}

TEST_F(HardeningTest, OptionListsWhoseProductIsABillionCases) {
  std::string samples, cells, nodes;
  for (int i = 0; i < 1000; ++i) {
    samples += (i ? ", " : "") + std::to_string(1000 + i);
    cells += (i ? ", " : "") + std::to_string(2 + i);
    nodes += (i ? ", " : "") + std::to_string(1 + i);
  }
  ExpectRunRefused("kind: moments\nrobots: [planar-2]\norders: [2]\nbackends:\n  - {name: monte-carlo, samples: [" +
                       samples + "], cells: [" + cells + "], angular_nodes: [" + nodes + "]}\n",
                   {"backends[0]", "1000 x 1 x 1000 x 1000", "limit"});
}

TEST_F(HardeningTest, PlanTrajectoryRateThatFillsTheMemory) {
  ExpectRunRefused(PlanConfig("{method: uniform}", "{iterations: 100}", "trajectory: {rate_hz: 1e9}\n"),
                   {"rate_hz", "1e+09"});
}

TEST_F(HardeningTest, PlanRrtStarIterationsWithoutABudget) {
  ExpectRunRefused(PlanConfig("{method: uniform}", "{iterations: 1e9}", "trajectory: {simulate: false}\n"),
                   {"iterations"});
}

TEST_F(HardeningTest, PlanRrtStarRangeThatNeverReachesTheGoal) {
  ExpectRunRefused(PlanConfig("{method: uniform}", "{iterations: 100, range: 1e-300}", "trajectory: {simulate: false}\n"),
                   {"range"});
}

TEST_F(HardeningTest, EmWithTwentyThousandComponentsOnAMillionSamples) {
  ExpectBadInput("density --robot ur10e --method em --components 20000 --samples 1e6",
                 {"--components", "20000", "memory", "--max-memory"});
}

TEST_F(HardeningTest, EmInsideAPlanConfigIsRefusedInValidation) {
  ExpectRunRefused(PlanConfig("{method: em, components: 20000, samples: 1e6}", "{iterations: 100}",
                              "trajectory: {simulate: false}\n"),
                   {"components", "20000", "memory"});
}

TEST_F(HardeningTest, HistogramSamplesOverTheMemoryLimit) {
  ExpectRunRefused("kind: density\nrobots: [ur10e]\nreference_samples: 1000\nhistogram: {cells: [4], samples: [1e12]}\n",
                   {"histogram.samples[0]", "1000000000000", "memory"});
}

TEST_F(HardeningTest, RobotFileWithAHundredThousandJoints) {
  std::string text = "name: long\nconvention: dh\njoints:\n";
  for (int i = 0; i < 100000; ++i) text += "  - {d: 0.001, a: 0.001, alpha: 90}\n";
  const std::string robot = Write("long.yaml", text);
  ExpectBadInput("moments --robot " + robot + " --order 2 --backend monte-carlo --sampler sobol",
                 {robot, "joints"});
}

// --- partial output or data loss ------------------------------------------------------------

TEST_F(HardeningTest, StdoutOnAFullDeviceFailsLoudly) {
  const Outcome outcome = RunBounded("moments --robot planar-2 --order 2 2>&1 >/dev/full");
  EXPECT_EQ(outcome.exit_code, 1) << outcome.output;
  EXPECT_EQ(std::count(outcome.output.begin(), outcome.output.end(), '\n'), 1) << outcome.output;
}

TEST_F(HardeningTest, OutOverAnExistingResultsFolderIsRefused) {
  const std::string config = Write("experiment.yaml", "kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\n");
  const std::string out = (dir_ / "out").string();
  ASSERT_EQ(RunBounded("run " + config + " --out " + out).exit_code, 0);
  const auto rows = std::filesystem::last_write_time(std::filesystem::path(out) / "rows.csv");
  ExpectBadInput("run " + config + " --out " + out, {"--out", out});
  EXPECT_EQ(std::filesystem::last_write_time(std::filesystem::path(out) / "rows.csv"), rows);
}

TEST_F(HardeningTest, OutOnAFifoIsRefused) {
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  ExpectBadInput("moments --robot planar-2 --order 2 --out " + fifo, {"--out", fifo});
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
}

TEST_F(HardeningTest, PlannerNamesThatAreNotFileNames) {
  for (const char* name : {"a/b", "../x"}) {
    ExpectRunRefused(PlanConfig("{method: uniform}", "{iterations: 50}", "trajectory: {simulate: false}\n",
                                std::string("[{name: '") + name + "', cost: j1}]"),
                     {"planners[0].name", name});
  }
}

// --- unclear or silently wrong --------------------------------------------------------------

TEST_F(HardeningTest, PresetJointCountOutOfRange) {
  ExpectBadInput("moments --robot planar-99999999999 --order 2", {"--robot", "planar-99999999999"});
  ExpectBadInput("moments --robot planar-65 --order 2", {"--robot", "planar-65", "64"});
}

TEST_F(HardeningTest, VeryLongRobotNameGivesOneBoundedLine) {
  const std::string name(5000, 'r');
  const Outcome outcome = ExpectBadInput("moments --robot " + name + " --order 2", {"--robot"});
  EXPECT_LT(outcome.output.size(), 2048u);
}

TEST_F(HardeningTest, SeedOutOfRangeIsNotClamped) {
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --seed 99999999999999999999", {"--seed"});
}

TEST_F(HardeningTest, NegativeSeedInADensityConfig) {
  ExpectRunRefused("kind: density\nrobots: [planar-3]\nreference_samples: 1000\nseed: -1\ngaussian: true\n",
                   {"seed", "-1"});
}

TEST_F(HardeningTest, LinkLengthThatOverflowsTheMoments) {
  const std::string robot = Write("arm.yaml", "name: arm\nconvention: planar\njoints:\n  - {length: 1e308}\n  - {length: 1e308}\n");
  ExpectBadInput("moments --robot " + robot + " --order 4", {robot});
}

TEST_F(HardeningTest, ScalarWhereAListIsExpected) {
  ExpectRunRefused("kind: moments\nrobots: [planar-2]\norders: 4\nbackends: [exact]\n", {"orders"});
}

TEST_F(HardeningTest, EmptyListIsNotTheDefault) {
  ExpectRunRefused("kind: density\nrobots: [planar-3]\nreference_samples: 1000\nem: {components: [2], samples: []}\n",
                   {"samples"});
}

TEST_F(HardeningTest, DuplicateKeys) {
  ExpectRunRefused("kind: moments\nrobots: [planar-2]\norders: [2]\norders: [3]\nbackends: [exact]\n", {"orders"});
}

TEST_F(HardeningTest, SecondYamlDocument) {
  ExpectRunRefused("kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\n---\nkind: density\n", {"document"});
}

TEST_F(HardeningTest, RepeatedSeedsInAPlanConfig) {
  std::string config = PlanConfig("{method: uniform}", "{iterations: 50}", "trajectory: {simulate: false}\n");
  config.replace(config.find("seeds: [1]"), 10, "seeds: [1, 1]");
  ExpectRunRefused(config, {"seeds"});
}

TEST_F(HardeningTest, RepeatedCommandLineFlags) {
  ExpectBadInput("moments --robot ur10e --order 2 --order 3", {"--order"});
}

TEST_F(HardeningTest, KeyWithANewlineGivesOneLine) {
  ExpectRunRefused("kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\n\"bad\\nkey\": 1\n", {"bad"});
}

TEST_F(HardeningTest, LargeNonYamlFileAsRobotGivesOneBoundedLine) {
  const std::string path = (dir_ / "big.txt").string();
  std::ofstream(path) << std::string(1300000, 'x');
  const Outcome outcome = ExpectBadInput("moments --robot " + path + " --order 2", {"--robot", path});
  EXPECT_LT(outcome.output.size(), 2048u);
}

TEST_F(HardeningTest, IntegersWithJunkAreRejected) {
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --samples 0x10", {"--samples", "0x10"});
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --samples \"5 \"", {"--samples"});
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --samples \" 5\"", {"--samples"});
}

}  // namespace
