// Hostile inputs through the real `wsd` binary (docs/limits.md, "Resource guards"): every one ends with exit code 2
// (bad input) or 1 (an I/O fault), exactly one line on stderr, and no results folder or file that
// claims to be complete. Resource guards refuse a run from its estimated cost before any work, so
// each case here returns at once.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "../address_sanitizer.h"
#include "cli_harness.h"

namespace {

using wsd::cli_test::CliFixture;
using wsd::cli_test::Outcome;

// A safety net, not a timing assertion (wsd::MemoryAndTimeCap).
const std::string kBound = wsd::MemoryAndTimeCap(4000, 60);

// `wsd ARGUMENTS REDIRECT` (by default stderr joins the captured stdout).
Outcome RunBounded(const std::string& arguments, const std::string& redirect = " 2>&1") {
  return wsd::cli_test::RunShell(kBound + WSD_BINARY + " " + arguments + redirect);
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
  static std::string PlanConfig(const std::string& density, const std::string& budget, const std::string& extra = "",
                                const std::string& objectives = "[{name: j1}]") {
    return "kind: plan\nrobot: ur10e\ndensity: " + density +
           "\ntask: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225],"
           " goal: {center: [1.28, 0.17], radius: 0.1}}\n"
           "scene: {obstacles: [{type: disc, center: [0, 0], radius: 0.3}]}\nobjectives: " +
           objectives + "\nbudget: " + budget + "\nseeds: [1]\n" + extra;
  }
};

const char* kFlatRobot = "name: flat\nconvention: dh\njoints:\n  - {d: 0.1, a: 0.5}\n  - {a: 0.4}\n";

TEST_F(HardeningTest, MonteCarloSampleCountAtTheIntegerLimit) {
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --samples 9223372036854775807",
                 {"--samples", "9223372036854775807"});
}

TEST_F(HardeningTest, MonteCarloSampleCountOverTheWorkAndMemoryLimits) {
  // 1e11 samples of ur10e to order 4: about 4e13 operations, and 0.85 GB of chunk sums.
  ExpectBadInput("moments --robot ur10e --order 4 --backend monte-carlo --samples 1e11",
                 {"--samples", "100000000000", "operations", "limit", "--max-work"});
  ExpectBadInput(
      "moments --robot ur10e --order 4 --backend monte-carlo --samples 1e11 --max-work 1e15 --max-memory 100M",
      {"--samples", "100000000000", "memory", "854 MB", "--max-memory"});
}

TEST_F(HardeningTest, LimitFlagsAreCheckedAndRaiseTheLimits) {
  ExpectBadInput("moments --robot ur10e --order 2 --max-memory lots", {"--max-memory", "lots"});
  ExpectBadInput("moments --robot ur10e --order 2 --max-work 1e9 --max-work 1e10", {"--max-work", "twice"});
  // 1e8 samples fit the defaults; a 1 MB memory limit refuses them, naming the limit.
  ExpectBadInput("moments --robot planar-2 --order 2 --backend monte-carlo --samples 1e9 --max-memory 1M",
                 {"--samples", "1000000000", "1.05 MB", "--max-memory"});
  const Outcome ok =
      RunBounded("moments --robot planar-2 --order 1 --backend monte-carlo --samples 1000 --max-memory 1M");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST_F(HardeningTest, RepetitionsThatOverflowTheRunCount) {
  ExpectRunRefused(
      "kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\nrepetitions: 9000000000000000000\n",
      {"repetitions", "9000000000000000000", "operations", "--max-work"});
}

TEST_F(HardeningTest, RepetitionsThatWouldRunForEver) {
  ExpectRunRefused("kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\nrepetitions: 1e11\n",
                   {"repetitions", "100000000000", "operations"});
}

TEST_F(HardeningTest, HistogramOnlyDensitySweepOnAFlatRobot) {
  Write("flat.yaml", kFlatRobot);
  ExpectRunRefused(
      "kind: density\nrobots: [flat.yaml]\nreference_samples: 1000\nmethods: [{name: histogram, cells: [4], samples: "
      "[1000]}]\n",
      {"methods[0]", "flat", "degenerate"});
}

TEST_F(HardeningTest, OptionListsWhoseProductIsABillionCases) {
  std::string samples, seeds, samplers;
  for (int i = 0; i < 1000; ++i) {
    samples += (i ? ", " : "") + std::to_string(1000 + i);
    seeds += (i ? ", " : "") + std::to_string(i);
    samplers += std::string(i ? ", " : "") + (i % 2 ? "sobol" : "pseudo");
  }
  ExpectRunRefused("kind: moments\nrobots: [planar-2]\norders: [2]\nbackends:\n  - {name: monte-carlo, samples: [" +
                       samples + "], seed: [" + seeds + "], sampler: [" + samplers + "]}\n",
                   {"backends[0]", "cases"});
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
  ExpectRunRefused(
      "kind: density\nrobots: [ur10e]\nreference_samples: 1000\nmethods: [{name: histogram, cells: [4], samples: "
      "[1e12]}]\n",
      {"methods[0].samples = 1000000000000", "memory"});
}

TEST_F(HardeningTest, MonteCarloSampleCountBeyondTheIntegerLimitIsNotClamped) {
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --samples 99999999999999999999",
                 {"--samples", "99999999999999999999"});
}

TEST_F(HardeningTest, SeedOutOfRangeIsNotClamped) {
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --seed 99999999999999999999", {"--seed"});
  // Compared as integers: 9.2e18 + 1 … + 512 round to the bound as doubles and were accepted.
  for (const char* seed : {"9200000000000000001", "9200000000000000512"})
    ExpectBadInput(std::string("moments --robot ur10e --order 2 --backend monte-carlo --samples 100 --seed ") + seed,
                   {"--seed", seed, "from 0 to 9200000000000000000"});
  EXPECT_EQ(RunBounded("moments --robot planar-2 --order 2 --backend monte-carlo --samples 100 --seed "
                       "9200000000000000000",
                       " >/dev/null 2>&1")
                .exit_code,
            0);
}

// N up to 10⁹, as docs/limits.md and a meta.json's shard allow (10 digits were refused).
TEST_F(HardeningTest, ShardCountsUpToABillion) {
  const std::string config =
      Write("sweep.yaml", "kind: moments\nname: s\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\n");
  EXPECT_EQ(RunBounded("run " + config + " --list --shard 0/1000000000", " >/dev/null 2>&1").exit_code, 0);
  ExpectBadInput("run " + config + " --list --shard 0/1000000001", {"--shard", "0/1000000001", "1000000000"});
  ExpectBadInput("run " + config + " --list --shard 0/99999999999", {"--shard", "0/99999999999"});
}

TEST_F(HardeningTest, RepeatedCommandLineFlags) {
  ExpectBadInput("moments --robot ur10e --order 2 --order 3", {"--order"});
}

TEST_F(HardeningTest, IntegersWithJunkAreRejected) {
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --samples 0x10", {"--samples", "0x10"});
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --samples \"5 \"", {"--samples"});
  ExpectBadInput("moments --robot ur10e --order 2 --backend monte-carlo --samples \" 5\"", {"--samples"});
}

TEST_F(HardeningTest, PlanarPresetsOutOfRangeStateTheRange) {
  ExpectBadInput("moments --robot planar-99999999999 --order 2", {"--robot", "planar-99999999999", "1 ... 64"});
  ExpectBadInput("moments --robot planar-65 --order 2", {"--robot", "planar-65", "1 ... 64"});
}

TEST_F(HardeningTest, EndlessFilesAndFoldersAreRefusedBeforeParsing) {
  // A device is refused before a byte is read; a regular file is read up to the size bound only
  // (robot_cli_test: a 1.3 MB robot file).
  ExpectBadInput("moments --robot /dev/zero --order 2", {"/dev/zero", "is a device"});
  std::filesystem::create_directories(dir_ / "folder.yaml");
  ExpectBadInput("moments --robot " + (dir_ / "folder.yaml").string() + " --order 2", {"folder.yaml", "is a folder"});
  // A URDF is read up to its own bound (urdf_test: the bound itself).
  const std::string urdf = Write("huge.urdf", "<robot name=\"arm\"><!--" + std::string(2 << 20, 'x') + "--></robot>");
  ExpectBadInput("moments --robot " + urdf + " --order 2", {urdf, "at most 1 MiB"});
  std::filesystem::create_directories(dir_ / "folder.urdf");
  ExpectBadInput("moments --robot " + (dir_ / "folder.urdf").string() + " --order 2", {"folder.urdf", "is a folder"});
}

TEST_F(HardeningTest, NegativeDensitySeedsAreNotWrapped) {
  ExpectRunRefused("kind: density\nrobots: [planar-2]\nreference_samples: 1000\nseed: -1\nmethods: [gaussian]\n",
                   {"seed", "-1", "non-negative"});
  ExpectRunRefused(PlanConfig("{method: em, components: 2, samples: 1000, seed: -1}", "{iterations: 100}",
                              "trajectory: {simulate: false}\n"),
                   {"density.seed", "-1"});
}

TEST_F(HardeningTest, ScalarOrdersRepeatedSeedsAndAnOverflowingLogEveryAreErrors) {
  ExpectRunRefused("kind: moments\nrobots: [planar-2]\norders: 4\nbackends: [exact]\n", {"orders", "4", "[4]"});
  std::string twice = PlanConfig("{method: gaussian}", "{iterations: 100}", "trajectory: {simulate: false}\n");
  twice.replace(twice.find("seeds: [1]"), 10, "seeds: [1, 2, 1]");
  ExpectRunRefused(twice, {"seeds[2]", "1", "already"});
  ExpectRunRefused(PlanConfig("{method: gaussian}", "{iterations: 100}", "trajectory: {log_every: 4294967297}\n"),
                   {"trajectory.log_every", "4294967297", "out of range"});
}

}  // namespace
