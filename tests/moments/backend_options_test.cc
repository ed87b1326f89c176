// Bad input to the moment back ends is an InputError naming the source, the key and the value (the
// CLI turns it into exit code 2 and one line): an order with no CUT rule, a grid of zero cells, an
// angular node count below the moment order + 1, a chain with no CUT rule. Options are validated by
// the registry (core/registry.h) from typed values, command-line flags or a config entry; an error
// a back end raises while computing carries only the option's name, and RethrowLocated names where
// the option came from.
#include <gtest/gtest.h>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {
namespace {

// Runs `action`, expecting an InputError with this key and value; returns its problem text.
template <typename Action>
std::string ExpectInputError(Action action, const std::string& key, const std::string& value) {
  try {
    action();
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), key);
    EXPECT_EQ(error.value(), value);
    EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << "one line";
    return error.problem();
  }
  ADD_FAILURE() << "no InputError for " << key << " = " << value;
  return "";
}

TEST(BackendOptions, CutOrderWithoutARuleIsRejected) {
  for (const char* name : {"cut:5", "cut:10", "cut-joint:3", "cut:x", "cut-joint:"}) {
    const std::string problem = ExpectInputError([&] { MomentBackend::Create(name); }, "name", name);
    if (std::string(name) != "cut-joint:") {
      EXPECT_NE(problem.find("4, 6, 8"), std::string::npos) << problem;
    }
  }
}

TEST(BackendOptions, GaussLegendreNeedsAPositiveNodeCount) {
  ExpectInputError([] { MomentBackend::Create("gauss-legendre:0"); }, "name", "gauss-legendre:0");
  ExpectInputError([] { MomentBackend::Create("gauss-legendre:-3"); }, "name", "gauss-legendre:-3");
  ExpectInputError([] { MomentBackend::Create("gauss-legendre"); }, "name", "gauss-legendre");
  ExpectInputError([] { MomentBackend::Create("gauss-legendre:1e400"); }, "name", "gauss-legendre:1e400");
  EXPECT_EQ(MomentBackend::Create("gauss-legendre:08")->name(), "gauss-legendre:8");
}

TEST(BackendOptions, ZeroGridCellsAreRejectedFromEverySource) {
  ExpectInputError([&] { MomentBackend::Create("convolution", {{"cells", 0LL}}); }, "cells", "0");
  const RegistryBase& registry = MomentBackends();
  ExpectInputError(
      [&] {
        registry.Select("convolution", {{"cells", "0"}}, OptionOrigin::Flags("--backend"));
      },
      "--cells", "0");
  const ConfigNode config =
      ConfigNode::Parse("backends:\n  - {name: convolution, cells: [16, 0]}\n", "experiment.yaml");
  try {
    registry.Expand(config["backends"][0]);
    ADD_FAILURE() << "zero cells accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "experiment.yaml");
    EXPECT_EQ(error.key(), "backends[0].cells[1]");
    EXPECT_EQ(error.value(), "0");
  }
}

TEST(BackendOptions, AnOptionOfAnotherBackendIsRejected) {
  const std::string problem = ExpectInputError(
      [] {
        MomentBackends().Select("exact", {{"samples", "10"}}, OptionOrigin::Flags("--backend"));
      },
      "--samples", "10");
  EXPECT_NE(problem.find("takes no options"), std::string::npos) << problem;
  ExpectInputError([] { MomentBackend::Create("monte-carlo", {{"cells", 3LL}}); }, "cells", "3");
  ExpectInputError(
      [] {
        MomentBackend::Create("monte-carlo", {{"sampler", std::string("halton")}});
      },
      "sampler", "halton");
  ExpectInputError([] { MomentBackend::Create("monte-carlo", {{"seed", -1LL}}); }, "seed", "-1");
}

TEST(BackendOptions, ListValuedConfigOptionsExpandToEveryCombination) {
  const ConfigNode config = ConfigNode::Parse(
      "b: {name: monte-carlo, samples: [10, 20, 30], sampler: [pseudo, sobol], orders: [2]}\n", "x.yaml");
  const std::vector<Selection> cases = MomentBackends().Expand(config["b"], {"orders"});
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[0].options.Int("samples"), 10);
  EXPECT_EQ(cases[0].options.Text("sampler"), "pseudo");
  EXPECT_EQ(cases[1].options.Text("sampler"), "sobol");
  EXPECT_EQ(cases[5].options.Int("samples"), 30);
  EXPECT_EQ(cases[5].options.Int("seed"), 1);  // the default
  const ConfigNode empty = ConfigNode::Parse("b: {name: monte-carlo, samples: []}\n", "x.yaml");
  ExpectInputError([&] { MomentBackends().Expand(empty["b"]); }, "b.samples", "[]");
  const ConfigNode typo = ConfigNode::Parse("b: {name: monte-carlo, sampels: 10}\n", "x.yaml");
  ExpectInputError([&] { MomentBackends().Expand(typo["b"]); }, "b.sampels", "10");
  const ConfigNode huge =
      ConfigNode::Parse("b: {name: convolution, cells: [" + std::string(999, '2') + "]}\n", "x.yaml");
  EXPECT_THROW(MomentBackends().Expand(huge["b"]), InputError);
}

TEST(BackendOptions, AngularNodesNotAboveTheOrderAreRejected) {
  const auto backend = MomentBackend::Create("convolution", {{"angular_nodes", 3LL}});
  const Chain chain = ResolveRobot("planar-2");
  ExpectInputError([&] { backend->Compute(chain, 4); }, "angular_nodes", "3");
  // M nodes are exact only for |k| < M: M = order is one too few.
  const std::string problem = ExpectInputError([&] { backend->Compute(chain, 3); }, "angular_nodes", "3");
  EXPECT_NE(problem.find("order + 1 = 4"), std::string::npos) << problem;
  EXPECT_NO_THROW(backend->Compute(chain, 2));
  ExpectInputError([&] { MomentBackend::Create("convolution", {{"angular_nodes", -1LL}}); }, "angular_nodes", "-1");
  const auto configured = MomentBackend::Create("convolution", {{"angular_nodes", 2LL}});
  const ConfigNode config = ConfigNode::Parse("backends: [{name: convolution, angular_nodes: 2}]\n", "e.yaml");
  ExpectInputError(
      [&] {
        try {
          configured->Compute(chain, 4);
        } catch (const InputError& error) {
          RethrowLocated(error, OptionOrigin::Config(config["backends"][0]));
        }
      },
      "backends[0].angular_nodes", "2");
}

TEST(BackendOptions, ChainWithoutAJointCutRuleIsRejected) {
  const auto backend = MomentBackend::Create("cut-joint:4");
  ExpectInputError([&] { backend->Compute(ResolveRobot("planar-7"), 2); }, "name", "cut-joint:4");
  try {
    try {
      backend->Compute(ResolveRobot("planar-7"), 2);
    } catch (const InputError& error) {
      RethrowLocated(error, OptionOrigin::Flags("--backend"));
    }
  } catch (const UnsupportedError& error) {  // still "unsupported", now naming the flag
    EXPECT_EQ(error.key(), "--backend");
    EXPECT_EQ(error.source(), "command line");
  }
}

TEST(BackendOptions, EveryBackendIsListedWithItsHelp) {
  const std::vector<std::string> names = MomentBackend::Names();
  for (const std::string name : {"exact", "monte-carlo", "gauss-legendre:m", "cut:K", "cut-joint:K", "convolution"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  const std::string help = MomentBackends().Help();
  for (const std::string flag : {"--samples", "--sampler", "--cells", "--angular-nodes", "--seed"})
    EXPECT_NE(help.find(flag), std::string::npos) << flag;
}

}  // namespace
}  // namespace wsd
