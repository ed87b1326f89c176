// One resource model for every kind (docs/limits.md, "Resource guards"): each kind states its work
// and memory from its config before running, and --max-work / --max-memory and a config's
// `limits:` apply to all of them; --list is bounded like a run. Every refusal is exit 2 with one
// line naming the key, before any work (so each case returns at once; the bound below is a net).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../address_sanitizer.h"
#include "cli_harness.h"

namespace {

using wsd::cli_test::CliFixture;
using wsd::cli_test::ExpectOneLineError;
using wsd::cli_test::Outcome;
using wsd::cli_test::RunShell;

namespace fs = std::filesystem;

const std::string kBound = wsd::MemoryAndTimeCap(4000, 120);

std::string Read(const std::string& path) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

// `text` with its first `from` replaced by `to` (the test fails when `from` is absent).
std::string Edit(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

class ResourceModelTest : public CliFixture {
 protected:
  ResourceModelTest() : CliFixture("wsd_resources_") {}
  void SetUp() override {
    CliFixture::SetUp();
    const std::string experiments = std::string(WSD_SOURCE_DIR) + "/experiments/";
    maps_ = Read(experiments + "dexterity_maps/experiment.yaml");
    paths_ = Read(experiments + "dexterity_paths/experiment.yaml");
    plan_ = Read(experiments + "dexterity_paths/plan.yaml");
    Write("plan.yaml", plan_);
  }
  // `wsd ARGUMENTS` under the bound: exit 2, one line, every fragment.
  void ExpectRefused(const std::string& arguments, const std::vector<std::string>& fragments) const {
    ExpectOneLineError(RunShell(kBound + WSD_BINARY + " " + arguments + " 2>&1"), fragments);
  }
  std::string maps_, paths_, plan_;
};

TEST_F(ResourceModelTest, ListingIsBoundedLikeARun) {
  // 10^12 runs of one sweep point: listing them would print for ever.
  const std::string huge = Write("huge.yaml",
                                 "kind: moments\nname: huge\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\n"
                                 "repetitions: 1000000000000\n");
  ExpectRefused("run " + huge + " --list", {huge});
  ExpectRefused("run " + huge + " --list --shard 3/7", {huge});
  ExpectRefused("run " + huge + " --list --max-runs 10", {huge});
  const std::string six = Write("six.yaml",
                                "kind: moments\nname: six\nrobots: [planar-2]\norders: [2]\n"
                                "backends: [exact]\nrepetitions: 6\n");
  ExpectRefused("run " + six + " --list --max-runs 5", {six, "runs = 6", "--max-runs"});
  const Outcome listed = wsd::cli_test::RunWsd("run " + six + " --list --max-runs 6", false);
  EXPECT_EQ(listed.exit_code, 0);
  EXPECT_NE(listed.output.find("# 6 runs"), std::string::npos) << listed.output;
  ExpectRefused("run " + six + " --list --shard 0/2 --max-runs 2", {six, "runs = 3"});
}

TEST_F(ResourceModelTest, DexterityMapsStateTheirWorkAndMemory) {
  ExpectRefused("run " + Write("o.yaml", Edit(maps_, "orientations: 512", "orientations: 1000000000")),
                {"orientations", "memory"});
  ExpectRefused("run " + Write("m.yaml", Edit(maps_, "samples: 100000000", "samples: 1e15")),
                {"monte_carlo.samples", "operations"});
  // The stock experiment is within the defaults, and just over a limit set below its estimate:
  // the reachability map of 147 x 147 points at 512 orientations is 5.5e10 operations.
  const std::string stock = Write("stock.yaml", maps_);
  ExpectRefused("run " + stock + " --max-work 5e10", {"orientations", "5e+10"});
  ExpectRefused("run " + Write("limited.yaml", maps_ + "limits: {work: 5e10}\n"), {"orientations", "limits.work"});
  ExpectRefused("run " + Write("tiny.yaml", maps_ + "limits: {memory: 1K}\n"), {"memory"});
}

TEST_F(ResourceModelTest, DexterityPathsAndPlansStateTheirWorkAndMemory) {
  ExpectRefused("run " + Write("s.yaml", Edit(paths_, "spacing: 0.1", "spacing: 1e-12")),
                {"scoring.spacing", "memory"});
  ExpectRefused("run " + Write("o.yaml", Edit(paths_, "orientations: 512", "orientations: 2000000000")),
                {"scoring.orientations"});
  const std::string fine = Edit(plan_, "step: 0.02}", "step: 1e-9}");
  ExpectRefused("run " + Write("fine.yaml", fine), {"reachability.step", "memory"});
  ExpectRefused("plan --config " + Write("fine_plan.yaml", fine), {"reachability.step"});
  // A plan's tree memory is governed by the same limit as every other kind.
  ExpectRefused("plan --config " + Write("plan.yaml", plan_) + " --max-memory 1M",
                {"budget.iterations", "--max-memory"});
}

TEST_F(ResourceModelTest, TheCommandLineWinsOverTheConfigsLimitsAndBadLimitsAreOneLine) {
  const std::string six =
      "kind: moments\nname: six\nrobots: [planar-2]\norders: [2]\nbackends: [{name: monte-carlo, "
      "samples: 100000}]\nrepetitions: 6\n";
  ExpectRefused("run " + Write("low.yaml", six + "limits: {work: 1e6}\n") + " --list", {"limits.work"});
  // --max-work raises what the config lowered: the listing and the run go ahead.
  EXPECT_EQ(
      wsd::cli_test::RunWsd("run " + Write("low2.yaml", six + "limits: {work: 1e6}\n") + " --list --max-work 1e13")
          .exit_code,
      0);
  ExpectRefused("run " + Write("bad.yaml", six + "limits: {memory: lots}\n"), {"limits.memory", "lots"});
  ExpectRefused("run " + Write("key.yaml", six + "limits: {cpu: 1}\n"), {"limits.cpu", "unknown key"});
  // The limits are no part of the config hash: a resume may raise them.
  const std::string out = (dir_ / "out").string();
  ASSERT_EQ(wsd::cli_test::RunWsd("run " + Write("a.yaml", six) + " --out " + out).exit_code, 0);
  EXPECT_EQ(
      wsd::cli_test::RunWsd("run " + Write("a.yaml", six + "limits: {work: 1e14}\n") + " --resume " + out).exit_code,
      0);
}

}  // namespace
