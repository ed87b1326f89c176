// The readers wsd fuzzes and the oracle applied to each input (docs/limits.md, "Fuzzing"). A
// reader may accept an input or reject it with an InputError whose message is one line of
// printable text (no control characters) of at most kMaxMessageBytes; anything else — another
// exception, a crash, a sanitizer report, a hang — is a defect. Shared by the libFuzzer targets
// (which abort on a defect, so libFuzzer keeps the input) and by the ctest test that replays the
// kept findings (tests/fuzz/fuzz_regression_test.cc). Header-only.
#pragma once

#include <unistd.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/gmm/gaussian_mixture.h"
#include "wsd/harness/run_engine.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/planning/scene.h"

namespace wsd::fuzz {

// Long enough for a source path, a key path, a value cut to its stated length and the problem.
inline constexpr size_t kMaxMessageBytes = 2048;

// Empty when `message` is one bounded printable line, else what is wrong with it.
inline std::string MessageDefect(const std::string& message) {
  if (message.empty()) return "empty message";
  if (message.size() > kMaxMessageBytes) return "message of " + std::to_string(message.size()) + " bytes";
  for (const char c : message) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) return "control character " + std::to_string(u) + " in the message";
  }
  return "";
}

// Runs `read()` (parse and validate one input); empty when the oracle holds, else the defect.
template <typename Read>
std::string Check(Read read) {
  try {
    read();
  } catch (const InputError& error) {
    const std::string defect = MessageDefect(error.what());
    return defect.empty() ? "" : defect + ": " + error.what();
  } catch (const std::exception& error) {
    return std::string("an exception that is not an InputError: ") + error.what();
  }
  return "";
}

// A robot file (kinematics/robot_file.h).
inline std::string CheckRobotFile(const std::string& text) {
  return Check([&] { RobotFromConfig(ConfigNode::Parse(text, "robot.yaml")); });
}

// A scene file (planning/scene.h): its obstacles and, when present, its goal.
inline std::string CheckScene(const std::string& text) {
  return Check([&] {
    const ConfigNode node = ConfigNode::Parse(text, "scene.yaml");
    SceneFromConfig(node);
    if (node.Has("goal")) GoalFromConfig(node["goal"]);
  });
}

// A mixture JSON file (GaussianMixture::FromJson).
inline std::string CheckMixtureJson(const std::string& text) {
  return Check([&] { GaussianMixture::FromJson(text, "mixture.json"); });
}

// An experiment config of any kind, through its runner's whole validation but not run
// (ValidateExperimentFile: no folder is made). The text is written to
// <temp>/wsd_fuzz_<pid>/experiments/fuzz/experiment.yaml beside a copy of `configs_dir`, so robot
// files named relative to the config resolve as they do in the repository.
inline std::string CheckExperimentConfig(const std::string& text, const std::string& configs_dir) {
  static const std::filesystem::path path = [&] {
    const std::filesystem::path root =
        std::filesystem::temp_directory_path() / ("wsd_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(root / "experiments" / "fuzz");
    std::filesystem::remove_all(root / "configs");
    std::filesystem::copy(configs_dir, root / "configs", std::filesystem::copy_options::recursive);
    return root / "experiments" / "fuzz" / "experiment.yaml";
  }();
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return Check([&] { ValidateExperimentFile(path.string()); });
}

}  // namespace wsd::fuzz
