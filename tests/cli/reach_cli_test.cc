// wsd reach and kind: reach-maps: the files, pose queries, bad input (one line, exit 2, nothing
// written), and the run engine's shards, merge and resume on maps.
#include <csignal>
#include <set>
#include <sstream>

#include "cli_harness.h"

namespace wsd {
namespace {

namespace fs = std::filesystem;
using cli_test::Outcome;
using cli_test::RunWsd;

using cli_test::FileText;

class ReachCliTest : public cli_test::CliFixture {
 protected:
  ReachCliTest() : CliFixture("wsd_reach_cli_") {}

  std::string WriteConfig() const {
    return Write("reach.yaml",
                 "kind: reach-maps\nrobots: [planar-3, ur10e]\ncells: [0.2]\nsamples: [200000]\n"
                 "weights: [manipulability, none]\norientation_cells: 72\n");
  }

  // The same runs, every one ok, and every map file byte for byte.
  static void ExpectSameFolder(const std::string& expected, const std::string& actual) {
    const auto ok_rows = [](const std::string& dir) {
      std::stringstream in(FileText(dir + "/rows.csv"));
      int ok = 0;
      for (std::string line; std::getline(in, line);) ok += line.size() > 4 && line.substr(line.size() - 4) == ",ok,";
      return ok;
    };
    EXPECT_EQ(ok_rows(actual), 4);
    EXPECT_EQ(ok_rows(expected), 4);
    std::set<std::string> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(expected)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("positions_", 0) == 0 || name.rfind("capability_", 0) == 0) files.insert(name);
    }
    EXPECT_EQ(files.size(), 8u);  // positions_<i>.csv and capability_<i>.h5 for 4 runs
    for (const std::string& name : files) {
      ASSERT_TRUE(fs::exists(actual + "/" + name)) << actual << "/" << name;
      EXPECT_EQ(FileText(actual + "/" + name), FileText(expected + "/" + name)) << actual << "/" << name;
    }
  }
};

TEST_F(ReachCliTest, AMapIsWrittenAndAnsweredPoseByPose) {
  const std::string out = (dir_ / "map").string();
  Outcome outcome = RunWsd("reach --robot planar-3 --cell 0.05 --samples 1e6 --orientation-cells 36 --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_EQ(FileText(out + "/positions.csv").rfind("x,y,S,S_stderr,R_bins,samples\n", 0), 0u);
  // Planar 3R of 1/3 m links at (0.5, 0.1): the wrist point x − ℓ3 (−sin φ, cos φ) is inside the
  // annulus [0, 2/3] for φ = −30° (|wrist| = 0.38: two solutions) and outside for φ = 60° (0.80).
  outcome = RunWsd("reach --map " + out + "/capability.h5 --position 0.5,0.1 --angle -30", false);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.output.find(",yes\n"), std::string::npos) << outcome.output;
  const double count = std::stod(outcome.output.substr(outcome.output.find('\n') + 1));
  EXPECT_NEAR(count, 2.0, 0.6) << outcome.output;  // N of a cell of ~40 samples
  outcome = RunWsd("reach --map " + out + "/capability.h5 --position 0.5,0.1 --angle 60", false);
  EXPECT_EQ(outcome.output, "solution_count,reachable\n0,no\n");
  outcome = RunWsd("reach --map " + out + "/capability.h5 --position 0.99,0.99 --angle 0", false);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_EQ(outcome.output, "solution_count,reachable\n0,no\n");
}

TEST_F(ReachCliTest, BadInputIsOneLineAndWritesNothing) {
  const std::string out = (dir_ / "out").string();
  ExpectBadInput("reach --robot ur10e --cell 0.1 --weight jacobian --out " + out, {"--weight", "jacobian"});
  ExpectBadInput("reach --robot planar-2 --cell 0.1 --out " + out, {"--weight", "planar-2 has 2"});
  ExpectBadInput("reach --robot ur10e --cell 0 --out " + out, {"--cell", "positive"});
  ExpectBadInput("reach --robot ur10e --cell -0.1 --out " + out, {"--cell"});
  ExpectBadInput("reach --robot ur10e --cell 0.0001 --out " + out, {"--cell"});
  ExpectBadInput("reach --robot ur10e --cell 0.1 --orientation-cells 50 --out " + out,
                 {"--orientation-cells", "50", "72, 576"});
  ExpectBadInput("reach --robot ur10e --cell 0.1 --samples 0 --out " + out, {"--samples"});
  ExpectBadInput("reach --robot ur10e --cell 0.05 --samples 1e12 --max-work 1e9 --out " + out, {"--"});
  EXPECT_FALSE(fs::exists(out));
  // A symlinked or special --out.
  fs::create_directories(dir_ / "real");
  fs::create_symlink(dir_ / "real", dir_ / "link");
  ExpectBadInput("reach --robot planar-3 --cell 0.1 --out " + (dir_ / "link").string(), {"--out"});
  EXPECT_TRUE(fs::is_empty(dir_ / "real"));
  const std::string file = Write("a-file", "x");
  ExpectBadInput("reach --robot planar-3 --cell 0.1 --out " + file, {"--out"});
  EXPECT_EQ(FileText(file), "x");
}

TEST_F(ReachCliTest, KindsThatScoreThePlainMeasureRefuseAWeight) {
  // The moments kind scores against the exact recursion, the density kind against plain samples.
  ExpectBadRunConfig("moments.yaml",
                     "kind: moments\nrobots: [planar-3]\norders: [2]\n"
                     "backends: [exact, {name: monte-carlo, weight: manipulability}]\n",
                     {"backends[1].weight", "manipulability", "exact recursion"});
  ExpectBadRunConfig("density.yaml",
                     "kind: density\nrobots: [planar-3]\nreference_samples: 1000\n"
                     "methods: [{name: maxent, order: 4, weight: [none, manipulability]}]\n",
                     {"methods[0].weight", "manipulability", "reach-accuracy"});
}

TEST_F(ReachCliTest, AnArmWithoutAnIkReferenceIsRefusedByName) {
  // planar-5: no closed-form IK, and planar, so no damped-least-squares pose reference either.
  ExpectBadRunConfig(
      "accuracy.yaml",
      "kind: reach-accuracy\nrobots: [ur10e, planar-5]\nreference: {points: 5, rotations: 10, poses: 100}\n"
      "methods: [{name: ik-map, cell: 0.2, orientations: 8}]\n",
      {"robots[1]", "no IK reference", "damped-least-squares"});
}

TEST_F(ReachCliTest, AMapFileThatIsTruncatedOrNotHdf5IsRefused) {
  const std::string out = (dir_ / "map").string();
  ASSERT_EQ(RunWsd("reach --robot planar-3 --cell 0.1 --samples 1e5 --out " + out).exit_code, 0);
  const std::string whole = FileText(out + "/capability.h5");
  const std::string truncated = Write("truncated.h5", whole.substr(0, whole.size() / 2));
  ExpectBadInput("reach --map " + truncated + " --position 0.1,0.1", {"truncated.h5"});
  const std::string text = Write("text.h5", "not hdf5\n");
  ExpectBadInput("reach --map " + text + " --position 0.1,0.1", {"text.h5", "not an HDF5 file"});
  ExpectBadInput("reach --map " + out + "/capability.h5 --position 0.1,0.1,0.2", {"--position", "2"});
  ExpectBadInput("reach --map " + out + "/capability.h5 --position 0.1,0.1 --quaternion 1,0,0,0", {"--quaternion"});
}

TEST_F(ReachCliTest, ShardsMergedAndAKilledRunResumedEqualTheUnshardedMaps) {
  const std::string config = WriteConfig();
  const std::string whole = (dir_ / "whole").string();
  ASSERT_EQ(RunWsd("run " + config + " --out " + whole, false).exit_code, 0);
  std::string shards;
  for (int k = 0; k < 2; ++k) {
    const std::string out = (dir_ / ("shard" + std::to_string(k))).string();
    ASSERT_EQ(RunWsd("run " + config + " --shard " + std::to_string(k) + "/2 --out " + out, false).exit_code, 0);
    shards += " " + out;
  }
  const std::string merged = (dir_ / "merged").string();
  ASSERT_EQ(RunWsd("merge " + merged + shards, false).exit_code, 0);
  ExpectSameFolder(whole, merged);
  const std::string torn = (dir_ / "torn").string();
  const Outcome killed = cli_test::RunShell("WSD_TEST_TEAR_RECORD=3 " + std::string(WSD_BINARY) + " run " + config +
                                            " --out " + torn + " 2>&1");
  EXPECT_EQ(killed.exit_code, 128 + SIGKILL) << killed.output;
  const Outcome resumed = RunWsd("run " + config + " --resume " + torn, false);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  ExpectSameFolder(whole, torn);
  // A lost map file: the resume redoes its run.
  fs::remove(torn + "/capability_1.h5");
  const Outcome repaired = RunWsd("run " + config + " --resume " + torn, false);
  ASSERT_EQ(repaired.exit_code, 0) << repaired.output;
  ExpectSameFolder(whole, torn);
}

}  // namespace
}  // namespace wsd
