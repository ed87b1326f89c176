// The sweep engine through the real `wsd` binary: run lists and sweep axes, crash safety and
// resume (SIGKILL at random instants and inside a row write, --retry-failed), shards and merge,
// progress on stderr.
// The reference for every interrupted or sharded run is the same sweep run in one go: rows must
// agree in every column except timings (columns ending in "time_s").
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"

namespace {

using wsd::cli_test::CliFixture;
using wsd::cli_test::ExpectOneLineError;
using wsd::cli_test::Outcome;

namespace fs = std::filesystem;

// Runs a shell command line; stdout, and stderr too when merged.
Outcome Shell(const std::string& command, bool merge_stderr = true) {
  return wsd::cli_test::RunShell(command + (merge_stderr ? " 2>&1" : ""));
}

std::string Wsd() { return WSD_BINARY; }

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A CSV record split into fields (quoted fields hold commas; quotes doubled).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    if (quoted && line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (line[i] == '"') {
      quoted = !quoted;
    } else if (line[i] == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += line[i];
    }
  }
  return fields;
}

// rows.csv with the timing columns blanked: the comparable content of a results folder.
std::vector<std::string> RowsWithoutTimings(const std::string& dir) {
  std::ifstream in(dir + "/rows.csv");
  std::stringstream text;
  text << in.rdbuf();
  std::vector<std::string> lines = Lines(text.str());
  if (lines.empty()) return lines;
  const std::vector<std::string> header = Fields(lines[0]);
  std::vector<std::string> rows;
  for (const std::string& line : lines) {
    std::vector<std::string> fields = Fields(line);
    std::string joined;
    for (size_t i = 0; i < fields.size(); ++i) {
      const std::string& column = i < header.size() ? header[i] : "";
      const bool timing = column.size() >= 6 && column.compare(column.size() - 6, 6, "time_s") == 0;
      joined += (i ? "|" : "") + ((timing && &line != &lines[0]) ? std::string("T") : fields[i]);
    }
    rows.push_back(joined);
  }
  return rows;
}

nlohmann::json Meta(const std::string& dir) {
  std::ifstream in(dir + "/meta.json");
  return nlohmann::json::parse(in);
}

// 24 Monte Carlo and exact runs over planar chains: deterministic given the seeds, fast.
const char* kSweep =
    "kind: moments\nname: tiny\nrobots: [planar-2]\norders: [2]\n"
    "backends: [exact, {name: monte-carlo, samples: [2000, 4000]}]\nrepetitions: 2\nseed: 5\n"
    "sweep:\n  robots[0]: [planar-2, planar-3]\n  orders: [[2], [3]]\n";

class SweepCliTest : public CliFixture {
 protected:
  SweepCliTest() : CliFixture("wsd_sweep_") {}
  void SetUp() override {
    CliFixture::SetUp();
    config_ = Write("sweep.yaml", kSweep);
    reference_ = (dir_ / "reference").string();
    const Outcome outcome = Shell(Wsd() + " run " + config_ + " --out " + reference_);
    ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  }
  std::string Out(const std::string& name) const { return (dir_ / name).string(); }
  std::string config_, reference_;
};

TEST_F(SweepCliTest, ListShowsEveryRunInOrderWithItsKeyAndTheCount) {
  const Outcome listed = Shell(Wsd() + " run " + config_ + " --list", false);
  ASSERT_EQ(listed.exit_code, 0);
  const std::vector<std::string> lines = Lines(listed.output);
  ASSERT_EQ(lines.size(), 26u);  // 2 robots × 2 orders × (1 exact + 2 monte-carlo) × 2 repetitions, hash, count
  EXPECT_EQ(lines[24].rfind("# config_hash ", 0), 0u) << lines[24];
  EXPECT_EQ(lines[24].size(), std::string("# config_hash ").size() + 16) << lines[24];
  EXPECT_EQ(lines.back(), "# 24 runs");
  // Robot outermost (first axis), then order, then the kind's own list (back end, repetition).
  const std::vector<std::pair<std::string, std::string>> expected_blocks = {
      {"planar-2", "2"}, {"planar-2", "3"}, {"planar-3", "2"}, {"planar-3", "3"}};
  for (size_t i = 0; i < 24; ++i) {
    EXPECT_EQ(lines[i].substr(0, lines[i].find('\t')), std::to_string(i));
    const nlohmann::json key = nlohmann::json::parse(lines[i].substr(lines[i].find('\t') + 1));
    EXPECT_EQ(key["run"]["robot"], expected_blocks[i / 6].first) << lines[i];
    EXPECT_EQ(key["run"]["order"], expected_blocks[i / 6].second) << lines[i];
    EXPECT_EQ(key["run"]["joints"], expected_blocks[i / 6].first.substr(7)) << lines[i];
    EXPECT_EQ(key["sweep"]["robots[0]"], expected_blocks[i / 6].first);
    EXPECT_EQ(key["run"]["backend"], i % 6 < 2 ? "exact" : "monte-carlo");
  }
  // Every key differs.
  std::set<std::string> keys;
  for (size_t i = 0; i < 24; ++i) keys.insert(lines[i].substr(lines[i].find('\t') + 1));
  EXPECT_EQ(keys.size(), 24u);
  // The rows of the run carry the same keys.
  std::ifstream in(reference_ + "/rows.csv");
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<std::string> rows = Lines(text.str());
  ASSERT_EQ(rows.size(), 25u);
  for (size_t i = 0; i < 24; ++i) EXPECT_EQ(Fields(rows[i + 1])[1], lines[i].substr(lines[i].find('\t') + 1));
}

TEST_F(SweepCliTest, ZipGroupVariesItsAxesTogether) {
  const std::string config = Write("zip.yaml",
                                   "kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\nrepetitions: 1\n"
                                   "sweep:\n  zip:\n    robots[0]: [planar-2, planar-5, planar-9]\n"
                                   "    orders: [[2], [4], [6]]\n  repetitions: [1, 2]\n");
  const Outcome listed = Shell(Wsd() + " run " + config + " --list", false);
  ASSERT_EQ(listed.exit_code, 0) << listed.output;
  const std::vector<std::string> lines = Lines(listed.output);
  ASSERT_EQ(lines.size(), 11u);  // 3 zipped points × (1 + 2 repetitions), the config hash, the count
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"2", "2"}, {"2", "2"}, {"2", "2"}, {"5", "4"}, {"5", "4"}, {"5", "4"}, {"9", "6"}, {"9", "6"}, {"9", "6"}};
  for (size_t i = 0; i < 9; ++i) {
    const nlohmann::json key = nlohmann::json::parse(lines[i].substr(lines[i].find('\t') + 1));
    EXPECT_EQ(key["run"]["joints"], expected[i].first);
    EXPECT_EQ(key["run"]["order"], expected[i].second);
  }
}

TEST_F(SweepCliTest, BadAxesAreOneLineErrorsNamingTheKeyAndLeaveNoFolder) {
  const std::string base = "kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\n";
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"sweep:\n  ordres: [[2]]", {"sweep.ordres", "unknown key path"}},
      {"sweep:\n  robots[3]: [planar-2]", {"sweep.robots[3]", "unknown key path"}},
      {"sweep:\n  orders: []", {"sweep.orders", "non-empty list"}},
      {"sweep:\n  orders: 4", {"sweep.orders", "non-empty list"}},
      {"sweep:\n  zip:\n    orders: [[2], [3]]\n    robots[0]: [planar-2]", {"sweep.robots[0]", "one length"}},
      {"sweep:\n  orders: [[2], [13]]", {"orders", "13", "sweep point", "sweep.orders"}},
      {"sweep:\n  robots[0]: [planar-2, planar-99999]", {"planar-99999", "sweep.robots[0]"}},
  };
  for (const auto& [sweep, fragments] : cases) {
    const std::string config = Write("bad.yaml", base + sweep + "\n");
    ExpectBadInput("run " + config + " --out " + Out("bad"), fragments);
    EXPECT_FALSE(fs::exists(Out("bad"))) << sweep;
  }
}

// A run's key is its identity (resume, merge and the gates match runs by it): two runs of one key —
// two robots of one name, a sweep axis listing one value twice — are refused before anything runs;
// a label tells the robots apart.
TEST_F(SweepCliTest, TwoRunsOfOneKeyAreRefusedUntilALabelTellsThemApart) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"kind: moments\nrobots: [planar-2, {robot: planar-2, limits_deg: [-10, 10]}]\norders: [2]\nbackends: [exact]\n",
       "runs 0 and 1"},
      {"kind: density\nrobots: [planar-2, {robot: planar-2, limits_deg: [-10, 10]}]\nreference_samples: 1000\n"
       "methods: [gaussian]\n",
       "runs 0 and 1"},
      {"kind: density\nrobots: [planar-2]\nreference_samples: 1000\nmethods: [{name: em, components: [2, 2]}]\n",
       "runs 0 and 1"},
      // The hint names lists of entries, not only robots.
      {"kind: density\nrobots: [planar-2]\nreference_samples: 1000\nmethods: [gaussian, gaussian]\n",
       "one entry twice"},
      {"kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\nsweep: {orders: [[2], [2]]}\n",
       "runs 0 and 1"},
  };
  for (const auto& [config, fragment] : cases) {
    const std::string path = Write("twice.yaml", config);
    for (const std::string& flags : std::vector<std::string>{"--out " + Out("twice"), "--list"}) {
      ExpectBadInput("run " + path + " " + flags, {path, "run_key", fragment, "same parameters"});
      EXPECT_FALSE(fs::exists(Out("twice"))) << config;
    }
  }
  // Labelled, the robots are two runs; em's K is a parameter, so K = 2 and K = 3 are two runs too.
  const std::string labelled =
      Write("labelled.yaml",
            "kind: density\nrobots: [planar-2, {robot: planar-2, label: narrow, limits_deg: [-10, 10]}]\n"
            "reference_samples: 1000\nmethods: [gaussian, {name: em, components: [2, 3], samples: 1000}]\n");
  const Outcome listed = Shell(Wsd() + " run " + labelled + " --list");
  ASSERT_EQ(listed.exit_code, 0) << listed.output;
  EXPECT_NE(listed.output.find("# 6 runs"), std::string::npos) << listed.output;
  EXPECT_NE(listed.output.find("\"robot\":\"narrow\""), std::string::npos) << listed.output;
  EXPECT_NE(listed.output.find("\"components\":\"3\""), std::string::npos) << listed.output;
}

TEST_F(SweepCliTest, RunCountLimitRefusedBeforeRunningUnlessRaised) {
  ExpectBadInput("run " + config_ + " --max-runs 23 --out " + Out("limited"), {"24", "--max-runs", "23"});
  EXPECT_FALSE(fs::exists(Out("limited")));
  EXPECT_EQ(Shell(Wsd() + " run " + config_ + " --max-runs 24 --out " + Out("limited")).exit_code, 0);
  // A run count beyond 64-bit range is refused (by the work guard, docs/limits.md), not overflowed.
  const std::string huge = Write("huge.yaml",
                                 "kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\n"
                                 "repetitions: 9000000000000000000\n"
                                 "sweep: {orders: [[2], [3], [4]]}\n");
  ExpectBadInput("run " + huge + " --out " + Out("huge"), {"repetitions", "9000000000000000000"});
  EXPECT_FALSE(fs::exists(Out("huge")));
}

TEST_F(SweepCliTest, KilledInsideARowWriteThenResumedGivesTheUninterruptedRows) {
  const std::vector<std::string> expected = RowsWithoutTimings(reference_);
  for (int record : {1, 2, 9, 25}) {  // 1: the header itself; 25: the last row
    const std::string out = Out("torn" + std::to_string(record));
    const Outcome killed =
        Shell("WSD_TEST_TEAR_RECORD=" + std::to_string(record) + " " + Wsd() + " run " + config_ + " --out " + out);
    EXPECT_EQ(killed.exit_code, 128 + SIGKILL) << killed.output;
    EXPECT_FALSE(Meta(out)["complete"].get<bool>());
    const Outcome resumed = Shell(Wsd() + " run " + config_ + " --resume " + out);
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_EQ(RowsWithoutTimings(out), expected) << "torn record " << record;
    EXPECT_TRUE(Meta(out)["complete"].get<bool>());
  }
}

TEST_F(SweepCliTest, KilledAtRandomInstantsThenResumedGivesTheUninterruptedRows) {
  // Slower runs (10^5 samples each) so that the kills land inside the sweep.
  const std::string config =
      Write("slow.yaml", std::string(kSweep).replace(std::string(kSweep).find("2000, 4000"), 10, "100000, 200000"));
  const std::string whole = Out("whole");
  ASSERT_EQ(Shell(Wsd() + " run " + config + " --out " + whole).exit_code, 0);
  const std::vector<std::string> expected = RowsWithoutTimings(whole);
  std::mt19937 random(12345);
  for (int attempt = 0; attempt < 6; ++attempt) {
    const std::string out = Out("killed" + std::to_string(attempt));
    std::string mode = "--out";
    for (int kill = 0; kill < 3; ++kill) {  // killed up to three times, resumed after each
      const pid_t child = fork();
      if (child == 0) {
        const std::string out_arg = out;
        execl(WSD_BINARY, WSD_BINARY, "run", config.c_str(), mode.c_str(), out_arg.c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
      }
      usleep(std::uniform_int_distribution<int>(0, 40000)(random));
      ::kill(child, SIGKILL);
      int status = 0;
      waitpid(child, &status, 0);
      if (fs::exists(out + "/meta.json")) {
        mode = "--resume";
      } else {
        fs::remove_all(out);  // killed before anything was recorded: start afresh
      }
    }
    const Outcome finished = Shell(Wsd() + " run " + config + " " + mode + " " + out);
    ASSERT_EQ(finished.exit_code, 0) << finished.output;
    EXPECT_EQ(RowsWithoutTimings(out), expected) << "attempt " << attempt;
  }
}

TEST_F(SweepCliTest, TornLastLineIsDroppedAndRerun) {
  const std::string out = Out("torn");
  fs::create_directories(out);
  fs::copy(reference_, out, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const std::string rows = out + "/rows.csv";
  const auto size = fs::file_size(rows);
  fs::resize_file(rows, size - 30);  // cut inside the last row
  const Outcome resumed = Shell(Wsd() + " run " + config_ + " --resume " + out);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("1 run now"), std::string::npos) << resumed.output;
  EXPECT_EQ(RowsWithoutTimings(out), RowsWithoutTimings(reference_));
}

// Runs that fail at run time, not at validation: the sweep point with artifacts.samples = 4000
// writes a 4000-point samples_<run>.csv per run, beyond a 64 KiB file-size limit (ulimit -f), so
// its three runs fail with the write error while the point with 10 samples succeeds.
TEST_F(SweepCliTest, RetryFailedRerunsExactlyTheFailedRunsInRunOrder) {
  const std::string config =
      Write("retry.yaml",
            "kind: density\nname: retry\nrobots: [planar-2]\nreference_samples: 4000\n"
            "grid_cells: 8\nseed: 1\nmethods: [{name: agm-hom, order: [2, 4], depth: 1, fitter: ceres}, gaussian]\n"
            "artifacts: {mixtures: true, samples: 10}\n"
            "sweep:\n  artifacts.samples: [10, 4000]\n");
  const std::string whole = Out("whole");
  ASSERT_EQ(Shell(Wsd() + " run " + config + " --out " + whole).exit_code, 0);
  const std::string failed = Out("failed");
  const Outcome limited =
      Shell("bash -c 'ulimit -f 64; trap \"\" XFSZ; exec " + Wsd() + " run " + config + " --out " + failed + "'");
  ASSERT_EQ(limited.exit_code, 1) << limited.output;
  const std::vector<std::string> rows = RowsWithoutTimings(failed);
  std::ifstream in(failed + "/rows.csv");
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<std::string> lines = Lines(text.str());
  ASSERT_EQ(lines.size(), 7u);
  for (int run = 0; run < 6; ++run) {
    const std::vector<std::string> fields = Fields(lines[static_cast<size_t>(run) + 1]);
    EXPECT_EQ(fields[0], std::to_string(run));
    EXPECT_EQ(fields[fields.size() - 2], run < 3 ? "ok" : "failed") << lines[static_cast<size_t>(run) + 1];
    if (run >= 3) {
      EXPECT_NE(fields.back().find("samples_" + std::to_string(run) + ".csv"), std::string::npos) << fields.back();
    }
    EXPECT_EQ(fs::exists(failed + "/samples_" + std::to_string(run) + ".csv"), run < 3);
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(failed))
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();

  // Without --retry-failed a resume re-runs nothing: the failed rows stay as they were.
  const std::string kept = Out("kept");
  fs::copy(failed, kept, fs::copy_options::recursive);
  const Outcome resumed = Shell(Wsd() + " run " + config + " --resume " + kept);
  EXPECT_EQ(resumed.exit_code, 1) << resumed.output;
  EXPECT_NE(resumed.output.find("0 run now, 3 failed"), std::string::npos) << resumed.output;
  EXPECT_EQ(RowsWithoutTimings(kept), rows);

  // With it, exactly the three failed runs run again, now without the limit: every row ends ok, in
  // run order, equal to the sweep run in one go.
  const Outcome retried = Shell(Wsd() + " run " + config + " --resume " + failed + " --retry-failed");
  ASSERT_EQ(retried.exit_code, 0) << retried.output;
  EXPECT_NE(retried.output.find("3 run now, 0 failed"), std::string::npos) << retried.output;
  EXPECT_EQ(RowsWithoutTimings(failed), RowsWithoutTimings(whole));
  for (int run = 3; run < 6; ++run) {
    const std::string samples = "/samples_" + std::to_string(run) + ".csv";
    EXPECT_EQ(Shell("cmp " + failed + samples + " " + whole + samples).exit_code, 0) << samples;
  }
  EXPECT_TRUE(Meta(failed)["complete"].get<bool>());
  EXPECT_EQ(Meta(failed)["runs_failed"].get<long long>(), 0);
}

TEST_F(SweepCliTest, ResumeWithAChangedConfigIsRefusedOnOneLine) {
  const std::string changed =
      Write("changed.yaml", std::string(kSweep).replace(std::string(kSweep).find("seed: 5"), 7, "seed: 6"));
  const Outcome outcome = Shell(Wsd() + " run " + changed + " --resume " + reference_);
  ExpectOneLineError(outcome, {"meta.json", "config_hash", "different config"});
  EXPECT_EQ(RowsWithoutTimings(reference_).size(), 25u);
}

TEST_F(SweepCliTest, ThreeShardsMergedEqualTheUnshardedRows) {
  std::string shards;
  for (int k = 0; k < 3; ++k) {
    const std::string out = Out("shard" + std::to_string(k));
    const Outcome outcome = Shell(Wsd() + " run " + config_ + " --shard " + std::to_string(k) + "/3 --out " + out);
    ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
    EXPECT_EQ(RowsWithoutTimings(out).size(), 9u);  // header + 8 of 24 runs
    shards += " " + out;
  }
  const std::string merged = Out("merged");
  const Outcome outcome = Shell(Wsd() + " merge " + merged + shards);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_EQ(RowsWithoutTimings(merged), RowsWithoutTimings(reference_));
  const nlohmann::json meta = Meta(merged);
  EXPECT_EQ(meta["config_hash"], Meta(reference_)["config_hash"]);
  EXPECT_EQ(meta["merged_from"].size(), 3u);
  EXPECT_TRUE(meta["complete"].get<bool>());

  // A missing shard: the runs of shard 2 (i mod 3 = 2) are listed; nothing is written.
  const Outcome missing = Shell(Wsd() + " merge " + Out("m2") + " " + Out("shard0") + " " + Out("shard1"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("missing runs 2, 5, 8, 11, 14, 17, 20, 23"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(Out("m2")));
  // A doubled shard.
  const Outcome doubled = Shell(Wsd() + " merge " + Out("m3") + shards + " " + Out("shard1"));
  EXPECT_EQ(doubled.exit_code, 1);
  EXPECT_NE(doubled.output.find("recorded twice 1, 4, 7, 10, 13, 16, 19, 22"), std::string::npos) << doubled.output;
  EXPECT_FALSE(fs::exists(Out("m3")));
}

TEST_F(SweepCliTest, GnuParallelShardsMergedEqualTheUnshardedRows) {
  const std::string merged = Out("parallel");
  const Outcome outcome =
      Shell("WSD=" + Wsd() + " bash " + WSD_SOURCE_DIR + "/scripts/sweep-parallel.sh " + config_ + " 2 " + merged);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("WSD_THREADS="), std::string::npos) << outcome.output;  // cores / shards each
  EXPECT_EQ(RowsWithoutTimings(merged), RowsWithoutTimings(reference_));
}

TEST_F(SweepCliTest, ShardsOfDifferentConfigsAreRefused) {
  const std::string other =
      Write("other.yaml", std::string(kSweep).replace(std::string(kSweep).find("seed: 5"), 7, "seed: 6"));
  ASSERT_EQ(Shell(Wsd() + " run " + config_ + " --shard 0/2 --out " + Out("a")).exit_code, 0);
  ASSERT_EQ(Shell(Wsd() + " run " + other + " --shard 1/2 --out " + Out("b")).exit_code, 0);
  const Outcome outcome = Shell(Wsd() + " merge " + Out("ab") + " " + Out("a") + " " + Out("b"));
  ExpectOneLineError(outcome, {"config_hash", "different configs"});
  EXPECT_FALSE(fs::exists(Out("ab")));
}

TEST_F(SweepCliTest, BadShardFlagsAreRefused) {
  for (const char* shard : {"3/3", "1", "a/2", "-1/2", "0/0"})
    ExpectBadInput("run " + config_ + " --shard " + shard + " --out " + Out("x"), {"--shard", shard});
}

TEST_F(SweepCliTest, ProgressGoesToStderrOnly) {
  const Outcome stdout_only = Shell(Wsd() + " run " + config_ + " --out " + Out("p1") + " 2>/dev/null", false);
  EXPECT_EQ(stdout_only.exit_code, 0);
  EXPECT_EQ(stdout_only.output, "");
  const Outcome stderr_only = Shell(Wsd() + " run " + config_ + " --out " + Out("p2") + " 2>&1 >/dev/null", false);
  EXPECT_NE(stderr_only.output.find("tiny: 24/24 runs, 0 failed"), std::string::npos) << stderr_only.output;
}

}  // namespace
