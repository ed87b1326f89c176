// Safe outputs through the real binary: I/O faults are exit 1 naming the file and leave the
// results folder marked incomplete; existing results are never silently replaced; special files are
// refused, and so are symlinks (never written through); default folders are unique.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_harness.h"

namespace {

using wsd::cli_test::CliFixture;
using wsd::cli_test::Outcome;
using wsd::cli_test::RunWsd;

namespace fs = std::filesystem;

// Runs a shell command line with stderr merged into stdout (unless the command redirects them).
Outcome Shell(const std::string& command, const std::string& redirect = " 2>&1") {
  return wsd::cli_test::RunShell(command + redirect);
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const char* kSweep = "kind: moments\nname: safe\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\nrepetitions: 3\n";

class OutputSafetyTest : public CliFixture {
 protected:
  OutputSafetyTest() : CliFixture("wsd_outputs_") {}
  std::string Out(const std::string& name) const { return (dir_ / name).string(); }
};

TEST_F(OutputSafetyTest, FullDiskDuringASweepIsExit1NamingTheFileAndTheFolderIsIncomplete) {
  // 600 rows of ~300 bytes do not fit in a 64 KiB file-size limit: a write fails with EFBIG.
  const std::string config = Write("big.yaml",
                                   "kind: moments\nname: full\nrobots: [planar-2]\norders: [2]\n"
                                   "backends: [exact]\nrepetitions: 600\n");
  const std::string out = Out("full");
  const Outcome outcome = Shell("bash -c 'ulimit -f 64; trap \"\" XFSZ; exec " + std::string(WSD_BINARY) + " run " +
                                config + " --out " + out + "'");
  EXPECT_EQ(outcome.exit_code, 1) << outcome.output;
  EXPECT_NE(outcome.output.find(out + "/rows.csv"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find("incomplete"), std::string::npos) << outcome.output;
  EXPECT_EQ(outcome.output.find("wrote"), std::string::npos) << outcome.output;
  std::ifstream meta(out + "/meta.json");
  EXPECT_FALSE(nlohmann::json::parse(meta)["complete"].get<bool>());
  // Every line that made it is whole (the failed record was truncated away).
  const std::string rows = Read(out + "/rows.csv");
  EXPECT_TRUE(rows.empty() || rows.back() == '\n');
}

TEST_F(OutputSafetyTest, StdoutWriteErrorsAreDetected) {
  const Outcome moments =
      Shell(std::string(WSD_BINARY) + " moments --robot planar-2 --order 2 --backend exact", " 2>&1 >/dev/full");
  EXPECT_EQ(moments.exit_code, 1) << moments.output;
  EXPECT_NE(moments.output.find("stdout"), std::string::npos) << moments.output;
  const Outcome list =
      Shell(std::string(WSD_BINARY) + " run " + Write("s.yaml", kSweep) + " --list", " 2>&1 >/dev/full");
  EXPECT_EQ(list.exit_code, 1) << list.output;
  EXPECT_NE(list.output.find("No space left"), std::string::npos) << list.output;
}

TEST_F(OutputSafetyTest, AnExistingResultsFolderIsRefusedUnlessForced) {
  const std::string config = Write("s.yaml", kSweep);
  const std::string out = Out("r");
  ASSERT_EQ(RunWsd("run " + config + " --out " + out).exit_code, 0);
  const std::string before = Read(out + "/rows.csv");
  ExpectBadInput("run " + config + " --out " + out, {out, "--out", "not empty", "--resume", "--force"});
  EXPECT_EQ(Read(out + "/rows.csv"), before);
  std::ofstream(out + "/other_run_file.csv") << "x\n";
  ASSERT_EQ(RunWsd("run " + config + " --out " + out + " --force").exit_code, 0);
  EXPECT_FALSE(fs::exists(out + "/other_run_file.csv"));  // --force replaces the folder's content
  // A non-empty folder that is not a results folder is never emptied.
  const std::string mine = Out("mine");
  fs::create_directories(mine);
  std::ofstream(mine + "/thesis.tex") << "precious\n";
  ExpectBadInput("run " + config + " --out " + mine + " --force", {mine, "no .wsd-owned marker"});
  EXPECT_EQ(Read(mine + "/thesis.tex"), "precious\n");
}

// --force empties only a folder wsd marked as its own: a folder with a meta.json that wsd did not
// write (another tool's, or a results folder copied without its marker) is left alone, and so is
// one whose marker is a symlink or names another kind of folder.
TEST_F(OutputSafetyTest, ForceEmptiesOnlyAFolderHoldingTheResultsMarker) {
  const std::string config = Write("s.yaml", kSweep);
  const std::string out = Out("r");
  ASSERT_EQ(RunWsd("run " + config + " --out " + out).exit_code, 0);
  EXPECT_EQ(Read(out + "/.wsd-owned").substr(0, 19), "wsd-owned: results\n");
  const std::string foreign = Out("foreign");
  fs::create_directories(foreign + "/sub");
  std::ofstream(foreign + "/meta.json") << "{\"config_hash\": \"x\", \"runs_total\": 1}\n";
  std::ofstream(foreign + "/thesis.tex") << "precious\n";
  std::ofstream(foreign + "/sub/figure.pdf") << "figure\n";
  ExpectBadInput("run " + config + " --out " + foreign + " --force", {foreign, "--out", "no .wsd-owned marker"});
  std::ofstream(foreign + "/.wsd-owned") << "wsd-owned: bench\n";
  ExpectBadInput("run " + config + " --out " + foreign + " --force", {foreign, "no .wsd-owned marker"});
  fs::remove(foreign + "/.wsd-owned");
  fs::create_symlink(out + "/.wsd-owned", foreign + "/.wsd-owned");
  ExpectBadInput("run " + config + " --out " + foreign + " --force", {foreign, "no .wsd-owned marker"});
  EXPECT_EQ(Read(foreign + "/thesis.tex"), "precious\n");
  EXPECT_EQ(Read(foreign + "/sub/figure.pdf"), "figure\n");
  // merge's OUT follows the same rule, and a merged folder is marked.
  ExpectBadInput("merge " + foreign + " " + out + " --force", {foreign, "OUT", "no .wsd-owned marker"});
  EXPECT_EQ(Read(foreign + "/thesis.tex"), "precious\n");
  const std::string merged = Out("merged");
  ASSERT_EQ(RunWsd("merge " + merged + " " + out).exit_code, 0);
  EXPECT_EQ(Read(merged + "/.wsd-owned").substr(0, 19), "wsd-owned: results\n");
  ASSERT_EQ(RunWsd("merge " + merged + " " + out + " --force").exit_code, 0);
}

TEST_F(OutputSafetyTest, DefaultFoldersOfRunsStartedInOneSecondDiffer) {
  const std::string config = Write("s.yaml", kSweep);
  const Outcome outcome = Shell("cd " + dir_.string() + " && (" + WSD_BINARY + " run " + config + " & " + WSD_BINARY +
                                " run " + config + " & " + WSD_BINARY + " run " + config + " & wait)");
  int folders = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_ / "results" / "safe")) {
    ++folders;
    const std::string rows = Read((entry.path() / "rows.csv").string());
    EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 4) << entry.path();  // header + 3 runs
  }
  EXPECT_EQ(folders, 3) << outcome.output;
}

TEST_F(OutputSafetyTest, SpecialFilesAndSymlinksAreRefused) {
  const std::string config = Write("s.yaml", kSweep);
  const std::string fifo = Out("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  ExpectBadInput("moments --robot planar-2 --order 2 --backend exact --out " + fifo, {fifo, "special file"});
  ExpectBadInput("run " + config + " --out " + fifo, {fifo, "not a folder"});
  ExpectBadInput("moments --robot planar-2 --order 2 --backend exact --out /dev/null", {"/dev/null", "special file"});
  EXPECT_TRUE(fs::is_fifo(fifo));
  // A symlink to a file: refused, the link and its target untouched.
  const std::string target = Out("target.csv"), link = Out("link.csv");
  std::ofstream(target) << "old\n";
  fs::create_symlink(target, link);
  ExpectBadInput("moments --robot planar-2 --order 2 --backend exact --out " + link, {link, "symlink"});
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(Read(target), "old\n");
  // A symlink to a folder: refused, nothing written into the target folder.
  const std::string folder = Out("real"), folder_link = Out("folder_link");
  fs::create_directories(folder);
  fs::create_directory_symlink(folder, folder_link);
  ExpectBadInput("run " + config + " --out " + folder_link, {folder_link, "symlink"});
  EXPECT_TRUE(fs::is_symlink(folder_link));
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST_F(OutputSafetyTest, AFailingConfigLeavesNoFolder) {
  const std::string config = Write("bad.yaml",
                                   "kind: moments\nname: bad\nrobots: [planar-2]\norders: [2]\n"
                                   "backends: [exact, cut-magic]\n");
  const Outcome outcome = Shell("cd " + dir_.string() + " && " + WSD_BINARY + " run " + config);
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "results"));
}

}  // namespace
