// Shared harness for the command-line tests: runs the real `wsd` binary (WSD_BINARY, defined for
// wsd_cli_tests only), gives each test a fresh temporary folder, and checks the bad-input contract
// (exit code 2, exactly one line, naming every expected fragment). Header-only.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace wsd::cli_test {

// The bytes of the file at `path` ("" when it cannot be read).
inline std::string FileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Outcome {
  int exit_code;
  std::string output;  // stdout, and stderr too when merged
};

// Runs a shell command line; its exit code (128 + the signal when a signal ended it) and what it
// wrote to stdout.
inline Outcome RunShell(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), output};
}

// Runs `wsd ARGUMENTS`; stdout and stderr together when `merge_stderr`, else stdout only.
inline Outcome RunWsd(const std::string& arguments, bool merge_stderr = true) {
  return RunShell(std::string(WSD_BINARY) + " " + arguments + (merge_stderr ? " 2>&1" : " 2>/dev/null"));
}

// Exit code 2, exactly one line, and every fragment in it.
inline void ExpectOneLineError(const Outcome& outcome, const std::vector<std::string>& fragments) {
  EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
  EXPECT_EQ(std::count(outcome.output.begin(), outcome.output.end(), '\n'), 1) << outcome.output;
  for (const std::string& fragment : fragments) {
    EXPECT_NE(outcome.output.find(fragment), std::string::npos)
        << "missing '" << fragment << "' in: " << outcome.output;
  }
}

// A fixture with an empty folder `dir_` = <temp>/<prefix><test name>, removed after the test.
class CliFixture : public ::testing::Test {
 protected:
  explicit CliFixture(std::string prefix) : prefix_(std::move(prefix)) {}

  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (prefix_ + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Writes `text` to dir_/name and returns the path.
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  // Runs `wsd ARGUMENTS` (stderr merged) and expects the one-line bad-input error; returns the
  // outcome for further checks.
  Outcome ExpectBadInput(const std::string& arguments, const std::vector<std::string>& fragments) const {
    const Outcome outcome = RunWsd(arguments);
    ExpectOneLineError(outcome, fragments);
    return outcome;
  }

  // Writes `config` to dir_/name and expects `wsd run` of it to give the one-line bad-input error,
  // naming the file and every fragment, and to leave no results folder.
  void ExpectBadRunConfig(const std::string& name, const std::string& config,
                          const std::vector<std::string>& fragments) const {
    const std::string path = Write(name, config);
    const std::string out = (dir_ / "out").string();
    const Outcome outcome = ExpectBadInput("run " + path + " --out " + out, fragments);
    EXPECT_NE(outcome.output.find(path), std::string::npos) << outcome.output;
    EXPECT_FALSE(std::filesystem::exists(out));
  }

  std::filesystem::path dir_;

 private:
  std::string prefix_;
};

}  // namespace wsd::cli_test
