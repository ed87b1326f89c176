// Replays every input kept for the fuzz targets — the seed corpora fuzz/corpus/<target>/ and the
// findings fuzz/regressions/<target>/ — through the same readers and the same oracle
// (fuzz/fuzz_oracle.h): a reader accepts the input or rejects it with one printable line of
// bounded length. A finding fixed once stays fixed in every ctest run, also without clang.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz_oracle.h"

namespace wsd::fuzz {
namespace {

const std::filesystem::path kFuzzDir = std::filesystem::path(WSD_SOURCE_DIR) / "fuzz";

// Every file of fuzz/corpus/<target>/ and fuzz/regressions/<target>/, sorted.
std::vector<std::filesystem::path> Inputs(const std::string& target) {
  std::vector<std::filesystem::path> inputs;
  for (const char* kind : {"corpus", "regressions"}) {
    const std::filesystem::path dir = kFuzzDir / kind / target;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.is_regular_file()) inputs.push_back(entry.path());
  }
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

std::string Contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void ReplayAll(const std::string& target, const std::function<std::string(const std::string&)>& check) {
  const std::vector<std::filesystem::path> inputs = Inputs(target);
  ASSERT_FALSE(inputs.empty()) << "no inputs for " << target;
  for (const std::filesystem::path& input : inputs) EXPECT_EQ(check(Contents(input)), "") << input;
}

TEST(FuzzRegression, RobotFile) { ReplayAll("robot_file", CheckRobotFile); }
TEST(FuzzRegression, Scene) { ReplayAll("scene", CheckScene); }
TEST(FuzzRegression, MixtureJson) { ReplayAll("mixture_json", CheckMixtureJson); }
TEST(FuzzRegression, Urdf) { ReplayAll("urdf", CheckUrdf); }
TEST(FuzzRegression, MetaJson) { ReplayAll("meta_json", CheckMetaJson); }
TEST(FuzzRegression, DensityFile) { ReplayAll("density_file", CheckDensityFile); }
TEST(FuzzRegression, ExperimentConfig) {
  const std::string experiments = (std::filesystem::path(WSD_SOURCE_DIR) / "experiments").string();
  ReplayAll("experiment_config", [&](const std::string& text) { return CheckExperimentConfig(text, experiments); });
}

// The oracle itself: a multi-line, a control character and an overlong message all fail it.
TEST(FuzzOracle, RejectsBadMessages) {
  EXPECT_EQ(MessageDefect("robot.yaml: joints[0].length = -1: must be positive"), "");
  EXPECT_NE(MessageDefect("line one\nline two"), "");
  EXPECT_NE(MessageDefect(std::string("tab\there")), "");
  EXPECT_NE(MessageDefect(std::string(kMaxMessageBytes + 1, 'x')), "");
  EXPECT_NE(Check([] { throw std::out_of_range("stoi"); }), "");
  EXPECT_EQ(Check([] { throw InputError("f.yaml", "k", "v", "bad"); }), "");
}

}  // namespace
}  // namespace wsd::fuzz
