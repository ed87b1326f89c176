// The results-folder rules through the real binary (docs/limits.md, "Files" and "One writer per
// results folder"): one writer per folder (flock, the holder's pid named, a killed holder never
// blocks), no symlink or special file followed or replaced, inputs never modified, an output that
// is an input refused, every input checked to be a regular file before it is opened, our own JSON
// checked key by key, and contradictory or empty command-line values refused. Every refusal is
// exit 2 with one line, and leaves every file as it was.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../address_sanitizer.h"
#include "cli_harness.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"

namespace {

using wsd::cli_test::CliFixture;
using wsd::cli_test::ExpectOneLineError;
using wsd::cli_test::Outcome;
using wsd::cli_test::RunShell;

namespace fs = std::filesystem;

const char* kSweep = "kind: moments\nname: rule\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\nrepetitions: 6\n";

// A plan config whose density is the mixture file `file`.
std::string PlanWithMixture(const std::string& file) {
  return "kind: plan\nrobot: ur10e\ndensity: {method: mixture-file, file: " + file +
         "}\ntask: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225], goal: "
         "{center: [1.28, 0.17], radius: 0.1}}\nscene: {obstacles: []}\nobjectives: [{name: j1}]\n"
         "budget: {iterations: 10}\nsteering: {range: 0.1, goal_bias: 0.05}\nseeds: [1]\ntrajectory: {simulate: "
         "false}\n";
}

class ResultsFolderRuleTest : public CliFixture {
 protected:
  ResultsFolderRuleTest() : CliFixture("wsd_rule_") {}
  void SetUp() override {
    CliFixture::SetUp();
    config_ = Write("sweep.yaml", kSweep);
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string Read(const std::string& path) {
    std::stringstream text;
    text << std::ifstream(path, std::ios::binary).rdbuf();
    return text.str();
  }
  // A complete results folder of the sweep (6 runs) at `name`.
  std::string Complete(const std::string& name) const {
    const std::string out = Path(name);
    EXPECT_EQ(wsd::cli_test::RunWsd("run " + config_ + " --out " + out).exit_code, 0);
    return out;
  }
  // Every file under `folder` with its bytes, to show that a refused command changed nothing.
  static std::map<std::string, std::string> Snapshot(const std::string& folder) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
      files[entry.path().string()] = fs::is_symlink(entry.symlink_status()) ? "-> " + fs::read_symlink(entry).string()
                                     : fs::is_regular_file(entry.symlink_status()) ? Read(entry.path().string())
                                                                                   : "(special)";
    return files;
  }
  std::string config_;
};

TEST_F(ResultsFolderRuleTest, ASecondWriterIsRefusedNamingTheHoldersPid) {
  const std::string out = Complete("r");
  const std::string busy = Path("busy");
  fs::create_directories(busy);
  const std::string pid = "process " + std::to_string(::getpid());
  const auto before = Snapshot(dir_.string());
  {
    const wsd::FolderLock held(out, "test");  // this process writes `out`
    ExpectBadInput("run " + config_ + " --resume " + out, {out, "--resume", pid});
    ExpectBadInput("run " + config_ + " --out " + out + " --force", {out, "--out", pid});
    ExpectBadInput("merge " + Path("m") + " " + out, {out, pid});  // a shard being written is not read
  }
  {
    const wsd::FolderLock merging(busy, "test");  // an output being written
    ExpectBadInput("merge " + busy + " " + out, {busy, pid});
  }
  fs::remove_all(Path("m"));
  EXPECT_EQ(Snapshot(dir_.string()), before);
  // Released with its holder: the same commands now work.
  EXPECT_EQ(wsd::cli_test::RunWsd("run " + config_ + " --resume " + out).exit_code, 0);
  EXPECT_EQ(wsd::cli_test::RunWsd("merge " + Path("m") + " " + out).exit_code, 0);
}

TEST_F(ResultsFolderRuleTest, ConcurrentResumesOfAKilledSweepRecordEveryRunOnce) {
  for (int round = 0; round < 3; ++round) {
    const std::string out = Path("killed" + std::to_string(round));
    // Killed (SIGKILL, holding the lock) inside its (round + 3)-th record: a stale lock and a torn line.
    const Outcome killed = RunShell("WSD_TEST_TEAR_RECORD=" + std::to_string(round + 3) + " " + WSD_BINARY + " run " +
                                    config_ + " --out " + out + " 2>&1");
    ASSERT_NE(killed.exit_code, 0) << killed.output;
    std::string script;
    for (int k = 0; k < 4; ++k)
      script += "(" + std::string(WSD_BINARY) + " run " + config_ + " --resume " + out + " >" + out + ".log" +
                std::to_string(k) + " 2>&1; echo $? >" + out + ".code" + std::to_string(k) + ") & ";
    RunShell(script + "wait");
    int succeeded = 0;
    for (int k = 0; k < 4; ++k) {
      const std::string code = Read(out + ".code" + std::to_string(k));
      const std::string log = Read(out + ".log" + std::to_string(k));
      if (code == "0\n") {
        ++succeeded;
      } else {
        // The holder's pid, or "another process" when it ended between the refusal and the lookup.
        ExpectOneLineError({std::stoi(code), log}, {out, "is in use by "});
      }
    }
    EXPECT_GE(succeeded, 1);
    std::istringstream rows(Read(out + "/rows.csv"));
    std::string line;
    std::getline(rows, line);
    std::multiset<std::string> runs;
    while (std::getline(rows, line)) runs.insert(line.substr(0, line.find(',')));
    EXPECT_EQ(runs, (std::multiset<std::string>{"0", "1", "2", "3", "4", "5"})) << Read(out + "/rows.csv");
    EXPECT_TRUE(nlohmann::json::parse(Read(out + "/meta.json"))["complete"].get<bool>());
  }
}

TEST_F(ResultsFolderRuleTest, SymlinksAndSpecialFilesInAResultsFolderAreRefusedBeforeAnythingChanges) {
  const std::string outside = Path("outside.txt");
  for (const std::string& file : std::vector<std::string>{"rows.csv", "meta.json"}) {
    const std::string out = Complete("link_" + file);
    std::ofstream(outside) << "precious\nno newline at the end";
    fs::rename(out + "/" + file, out + "/" + file + ".real");
    fs::create_symlink(outside, out + "/" + file);
    const auto before = Snapshot(dir_.string());
    ExpectBadInput("run " + config_ + " --resume " + out, {out + "/" + file, "symlink"});
    EXPECT_EQ(Snapshot(dir_.string()), before);  // the link's target was not truncated
    ExpectBadInput("merge " + Path("m") + " " + out, {out + "/" + file, "symlink"});
    EXPECT_FALSE(fs::exists(Path("m")));
  }
  // An artifact that is a symlink (to /etc/passwd) or a FIFO: never copied, never opened.
  const std::string shard = Complete("shard");
  fs::create_symlink("/etc/passwd", shard + "/notes.txt");
  ExpectBadInput("merge " + Path("m") + " " + shard, {shard + "/notes.txt", "symlink"});
  EXPECT_FALSE(fs::exists(Path("m")));
  fs::remove(shard + "/notes.txt");
  ASSERT_EQ(::mkfifo((shard + "/pipe.csv").c_str(), 0644), 0);
  ExpectBadInput("merge " + Path("m") + " " + shard, {shard + "/pipe.csv", "FIFO"});
  ExpectBadInput("run " + config_ + " --resume " + shard, {shard + "/pipe.csv", "FIFO"});
  EXPECT_FALSE(fs::exists(Path("m")));
  // The folder itself: a symlink to a results folder is refused as --resume, --out and a shard.
  fs::remove(shard + "/pipe.csv");
  fs::create_directory_symlink(shard, Path("shard_link"));
  ExpectBadInput("run " + config_ + " --resume " + Path("shard_link"), {"shard_link", "symlink"});
  ExpectBadInput("merge " + Path("m") + " " + Path("shard_link"), {"shard_link", "symlink"});
  ExpectBadInput("run " + config_ + " --out " + Path("shard_link") + " --force", {"shard_link", "symlink"});
  EXPECT_EQ(Read(shard + "/rows.csv").size() > 0, true);
}

TEST_F(ResultsFolderRuleTest, NoCommandModifiesItsInputsAndAnOutputThatIsAnInputIsRefused) {
  const std::string s0 = Complete("s0");
  const auto before = Snapshot(dir_.string());
  ExpectBadInput("merge " + s0 + " " + s0 + " " + s0 + " --force", {s0, "is also an input"});
  ExpectBadInput("merge " + dir_.string() + "/./s0/ " + s0 + " --force", {"is also an input"});
  ExpectBadInput("merge " + dir_.string() + " " + s0 + " --force", {"holds the input"});
  ExpectBadInput("merge " + s0 + "/sub " + s0, {"lies inside the input"});
  // --force on a folder holding the config would delete the config.
  const std::string holder = Complete("holder");
  fs::copy_file(config_, holder + "/sweep.yaml");
  ExpectBadInput("run " + holder + "/sweep.yaml --out " + holder + " --force", {holder, "holds the input"});
  EXPECT_TRUE(fs::exists(holder + "/sweep.yaml"));
  fs::remove_all(holder);
  EXPECT_EQ(Snapshot(dir_.string()), before);
  const std::string robot =
      Write("arm.yaml", "name: arm\nconvention: planar\njoints: [{length: 1, limits: [-90, 90]}]\n");
  ExpectBadInput("moments --robot " + robot + " --order 2 --backend exact --out " + robot, {"is also an input"});
  EXPECT_EQ(Read(robot).rfind("name: arm", 0), 0u);
}

TEST_F(ResultsFolderRuleTest, EveryInputPathThatIsAFifoOrADeviceIsRefusedWithoutBlocking) {
  const std::string fifo = Path("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string bound = "timeout -s KILL 60 ";
  auto expect = [&](const std::string& arguments, const std::vector<std::string>& fragments) {
    ExpectOneLineError(RunShell(bound + WSD_BINARY + " " + arguments + " 2>&1"), fragments);
  };
  expect("run " + fifo, {fifo, "FIFO"});
  expect("run /dev/zero", {"/dev/zero", "device"});
  expect("moments --robot " + fifo + " --order 2", {fifo, "FIFO"});
  expect("density --robot " + fifo + " --order 2 --depth 1 --fitter ceres", {fifo, "FIFO"});
  expect("plan --config " + fifo, {fifo, "FIFO"});
  const std::string robot_fifo = Write("robot_fifo.yaml", std::string(kSweep).replace(33, 10, "[" + fifo + "]"));
  expect("run " + robot_fifo, {fifo, "FIFO"});
  const std::string urdf_fifo = Path("arm.urdf");
  ASSERT_EQ(::mkfifo(urdf_fifo.c_str(), 0644), 0);
  expect("moments --robot " + urdf_fifo + " --order 2", {urdf_fifo, "FIFO"});
  const std::string plan = Write("plan.yaml", PlanWithMixture(fifo));
  expect("run " + plan, {fifo, "FIFO"});
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST_F(ResultsFolderRuleTest, OurOwnJsonIsCheckedKeyByKeyWithOneLine) {
  const std::string out = Complete("r");
  const std::string meta_path = out + "/meta.json";
  const nlohmann::json meta = nlohmann::json::parse(Read(meta_path));
  struct Case {
    std::string text, key;
  };
  std::vector<Case> cases = {{"[1]", "(top level)"}, {"{", "not valid JSON"}, {"", "not valid JSON"}};
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, nlohmann::json>>{{"config_hash", 5},
                                                           {"shard", nullptr},
                                                           {"shard", {{"index", 2}, {"count", 2}}},
                                                           {"shard", {{"index", "0"}, {"count", 1}}},
                                                           {"runs_total", "6"},
                                                           {"runs_total", -1},
                                                           {"runs_total", 1e300},
                                                           {"runs_total", 1ULL << 63},
                                                           {"build", "x"},
                                                           {"complete", 1},
                                                           {"date_utc", 7}}) {
    nlohmann::json bad = meta;
    bad[key] = value;
    cases.push_back({bad.dump(), key});
  }
  nlohmann::json missing = meta;
  missing.erase("config_hash");
  cases.push_back({missing.dump(), "config_hash"});
  for (const Case& test : cases) {
    std::ofstream(meta_path) << test.text;
    for (const std::string& command : {"run " + config_ + " --resume " + out, "merge " + Path("m") + " " + out}) {
      const Outcome outcome = wsd::cli_test::RunWsd(command);
      ExpectOneLineError(outcome, {meta_path, test.key});
      EXPECT_EQ(outcome.output.find("json.exception"), std::string::npos) << outcome.output;
    }
    EXPECT_FALSE(fs::exists(Path("m")));
  }
}

TEST_F(ResultsFolderRuleTest, MergeNeverAllocatesPerRunIndexOfAClaimedRunCount) {
  const std::string out = Complete("r");
  nlohmann::json meta = nlohmann::json::parse(Read(out + "/meta.json"));
  meta["runs_total"] = 400000000;
  std::ofstream(out + "/meta.json") << meta.dump();
  const Outcome outcome =
      RunShell(wsd::MemoryAndTimeCap(1000, 60) + WSD_BINARY + " merge " + Path("m") + " " + out + " 2>&1");
  EXPECT_EQ(outcome.exit_code, 1) << outcome.output;
  EXPECT_NE(outcome.output.find("missing runs 6, 7, 8"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find("(399999994 in all)"), std::string::npos) << outcome.output;
  EXPECT_FALSE(fs::exists(Path("m")));
}

TEST_F(ResultsFolderRuleTest, TheCommandLineRefusesContradictionsAndEmptyValuesAndQuotesPaths) {
  const std::string s0 = Complete("s0");
  // Flags anywhere: before OUT as after the shards.
  EXPECT_EQ(wsd::cli_test::RunWsd("merge --force " + Path("m") + " " + s0).exit_code, 0);
  EXPECT_EQ(wsd::cli_test::RunWsd("merge " + Path("m") + " --force " + s0).exit_code, 0);
  ExpectBadInput("merge " + Path("m2"), {"DIR", "missing"});
  ExpectBadInput("run " + config_ + " --list --resume " + s0, {"--list", "--resume"});
  ExpectBadInput("run " + config_ + " --list --out " + Path("x"), {"--list", "--out"});
  ExpectBadInput("run " + config_ + " --resume " + s0 + " --force", {"--resume", "--force"});
  ExpectBadInput("run " + config_ + " --resume " + s0 + " --out " + Path("x"), {"--resume", "--out"});
  ExpectBadInput("run " + config_ + " --force", {"--force", "--out"});
  ExpectBadInput("run " + config_ + " --out ''", {"--out", "empty"});
  ExpectBadInput("run " + config_ + " --out=", {"--out", "empty"});
  ExpectBadInput("merge '' " + s0, {"empty"});
  // A leading dash is an option unless after `--`.
  ExpectBadInput("merge -x " + s0, {"-x", "unknown option"});
  const Outcome dashed = RunShell("cd " + dir_.string() + " && " + WSD_BINARY + " merge -- -x " + s0 + " 2>&1");
  EXPECT_EQ(dashed.exit_code, 0) << dashed.output;
  EXPECT_TRUE(fs::exists(dir_ / "-x" / "rows.csv"));
  EXPECT_FALSE(fs::exists(Path("x")));
  // A folder name holding a newline is printed on one line, escaped.
  const std::string odd = dir_.string() + "/new\nline";
  const Outcome quoted = RunShell(std::string(WSD_BINARY) + " run " + config_ + " --out '" + odd + "' 2>&1 >/dev/null");
  EXPECT_EQ(quoted.exit_code, 0) << quoted.output;
  EXPECT_NE(quoted.output.find("new\\nline/rows.csv"), std::string::npos) << quoted.output;
  EXPECT_EQ(quoted.output.find("new\nline"), std::string::npos) << quoted.output;
}

TEST_F(ResultsFolderRuleTest, AMessageNeverEchoesMoreThanAShortTokenOfAFile) {
  const std::string secret(300, 'S');
  const std::string top = Write("top.yaml", secret + "\n");
  const Outcome whole = ExpectBadInput("run " + top, {top});
  EXPECT_EQ(whole.output.find(std::string(wsd::kMaxFileValueShown + 1, 'S')), std::string::npos) << whole.output;
  const std::string key = Write("key.yaml", std::string(kSweep) + secret + ": 1\n");
  const Outcome keyed = ExpectBadInput("run " + key, {key, "unknown key"});
  EXPECT_EQ(keyed.output.find(std::string(wsd::kMaxFileKeyShown + 1, 'S')), std::string::npos) << keyed.output;
  const std::string json = Write("mixture.json", "{\"dim\": 3, \"components\": [" + secret + "]}");
  const std::string plan = Write("plan.yaml", PlanWithMixture(json));
  const Outcome mixture = ExpectBadInput("run " + plan, {json, "byte"});
  EXPECT_EQ(mixture.output.find("SSSS"), std::string::npos) << mixture.output;
}

}  // namespace

namespace {

// rows.csv as lines (header first).
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A file's size is checked before a byte of it is read: a sparse rows.csv of 5 GB (4 GiB is the
// bound) and a meta.json of 1 GB (16 MiB) are refused at once under a 1 GB address-space cap, and
// left as they were.
TEST_F(ResultsFolderRuleTest, FilesOverTheirBoundAreRefusedBeforeAByteIsRead) {
  for (const char* file : {"rows.csv", "meta.json"}) {
    const std::string out = Complete(std::string("big_") + file);
    const std::uintmax_t size = std::string(file) == "rows.csv" ? 5000000000ULL : 1000000000ULL;
    fs::resize_file(out + "/" + file, size);
    for (const std::string& command : {" run " + config_ + " --resume " + out, " merge " + Path("m") + " " + out}) {
      const Outcome outcome = RunShell(wsd::MemoryAndTimeCap(1000, 60) + WSD_BINARY + command + " 2>&1");
      ExpectOneLineError(outcome, {out + "/" + file, "holds more than"});
      EXPECT_EQ(fs::file_size(out + "/" + file), size);
      EXPECT_FALSE(fs::exists(Path("m")));
    }
  }
}

// A row's status is one of the statuses wsd writes: `OKAY`, `Failed` or an empty status is a
// damaged row for resume and merge (before, `OKAY` counted as done and never re-ran).
TEST_F(ResultsFolderRuleTest, ARowStatusThatWsdNeverWritesIsRefused) {
  for (const char* status : {"OKAY", "Failed", ""}) {
    const std::string out = Complete(std::string("status_") + status);
    const std::vector<std::string> lines = Lines(Read(out + "/rows.csv"));
    std::string text;
    for (size_t i = 0; i < lines.size(); ++i) {
      std::string line = lines[i];
      if (i == 3) line.replace(line.rfind(",ok,"), 4, std::string(",") + status + ",");
      text += line + "\n";
    }
    std::ofstream(out + "/rows.csv") << text;
    const auto before = Snapshot(out);
    ExpectBadInput("run " + config_ + " --resume " + out, {out + "/rows.csv", "line 4", "status", "not a run status"});
    ExpectBadInput("merge " + Path("m") + " " + out, {out + "/rows.csv", "line 4", "not a run status"});
    EXPECT_EQ(Snapshot(out), before);
    EXPECT_FALSE(fs::exists(Path("m")));
  }
}

// A middle row removed from a complete folder is re-run by resume and lands in its place: the rows
// are in run order, as those of an uninterrupted run.
TEST_F(ResultsFolderRuleTest, ResumeAfterAMiddleRowWasRemovedKeepsRunOrder) {
  const std::string out = Complete("middle");
  const std::vector<std::string> lines = Lines(Read(out + "/rows.csv"));
  ASSERT_EQ(lines.size(), 7u);
  std::string text;
  for (size_t i = 0; i < lines.size(); ++i)
    if (i != 3) text += lines[i] + "\n";
  std::ofstream(out + "/rows.csv") << text;
  ASSERT_EQ(wsd::cli_test::RunWsd("run " + config_ + " --resume " + out).exit_code, 0);
  const std::vector<std::string> resumed = Lines(Read(out + "/rows.csv"));
  ASSERT_EQ(resumed.size(), lines.size());
  for (size_t i = 1; i < resumed.size(); ++i) EXPECT_EQ(resumed[i].substr(0, 2), std::to_string(i - 1) + ",");
}

}  // namespace
