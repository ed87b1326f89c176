// The readers wsd fuzzes and the oracle applied to each input (docs/limits.md, "Fuzzing"). A
// reader may accept an input or reject it with an InputError whose message is one line of
// printable text (no control characters) of at most kMaxMessageBytes; anything else — another
// exception, a crash, a sanitizer report, a hang — is a defect. Shared by the libFuzzer targets
// (which abort on a defect, so libFuzzer keeps the input) and by the ctest test that replays the
// kept findings (tests/fuzz/fuzz_regression_test.cc). Header-only.
#pragma once

#include <exception>
#include <string>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/density/density_file.h"
#include "wsd/gmm/gaussian_mixture.h"
#include "wsd/harness/results_folder.h"
#include "wsd/harness/run_engine.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/kinematics/urdf_robot.h"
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

// A density file (density/density_file.h): a mixture or a maximum-entropy density, the latter
// through its normalisation check.
inline std::string CheckDensityFile(const std::string& text) {
  return Check([&] { DensityFromJson(text, "density.json"); });
}

// An experiment config of any kind, through its runner's whole validation but not run
// (ValidateExperiment: no folder is made, nothing is written), as if it were a file beside
// experiments/dexterity_paths/plan.yaml of the source tree `experiments_dir`: robot files named
// relative to the config (../../configs/robots/...) and a dexterity-paths experiment's plan.yaml
// resolve as they do in the repository.
inline std::string CheckExperimentConfig(const std::string& text, const std::string& experiments_dir) {
  const std::string path = experiments_dir + "/dexterity_paths/fuzz-input.yaml";
  return Check([&] { ValidateExperiment(ConfigNode::Parse(text, path), path); });
}

// A URDF file (kinematics/urdf_robot.h) with its default base and tip.
inline std::string CheckUrdf(const std::string& text) {
  return Check([&] { UrdfFromText(text, "robot.urdf"); });
}

// A results folder's meta.json as `--resume` and `merge` read it back (harness/results_folder.h).
inline std::string CheckMetaJson(const std::string& text) {
  return Check([&] { ParseMetaJson(text, "results/meta.json", "DIR"); });
}

}  // namespace wsd::fuzz
