// Bad input to the quadrature and convolution back ends is an InputError naming the source, the
// key and the value (the CLI turns it into exit code 2 and one line): an order with no CUT rule, a
// grid of zero cells, an angular node count below the moment order + 1, a chain with no CUT rule.
#include <gtest/gtest.h>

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
    const std::string problem = ExpectInputError([&] { MomentBackend::Create(name); }, "--backend", name);
    if (std::string(name) != "cut-joint:") {
      EXPECT_NE(problem.find("valid K: 4, 6, 8"), std::string::npos) << problem;
    }
  }
}

TEST(BackendOptions, GaussLegendreNeedsAPositiveNodeCount) {
  ExpectInputError([] { MomentBackend::Create("gauss-legendre:0"); }, "--backend", "gauss-legendre:0");
  ExpectInputError([] { MomentBackend::Create("gauss-legendre:-3"); }, "--backend", "gauss-legendre:-3");
  ExpectInputError([] { MomentBackend::Create("gauss-legendre"); }, "--backend", "gauss-legendre");
}

TEST(BackendOptions, ZeroGridCellsAreRejected) {
  MomentOptions options;
  options.cells = 0;
  ExpectInputError([&] { MomentBackend::Create("convolution", options); }, "--cells", "0");
  options.source = "experiment.yaml";
  options.key_prefix = "backends[3].";
  try {
    MomentBackend::Create("convolution", options);
    ADD_FAILURE() << "zero cells accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "experiment.yaml");
    EXPECT_EQ(error.key(), "backends[3].cells");
  }
}

TEST(BackendOptions, AngularNodesNotAboveTheOrderAreRejected) {
  MomentOptions options;
  options.angular_nodes = 3;
  const auto backend = MomentBackend::Create("convolution", options);
  const Chain chain = ResolveRobot("planar-2");
  ExpectInputError([&] { backend->Compute(chain, 4); }, "--angular-nodes", "3");
  // M nodes are exact only for |k| < M: M = order is one too few.
  const std::string problem = ExpectInputError([&] { backend->Compute(chain, 3); }, "--angular-nodes", "3");
  EXPECT_NE(problem.find("order + 1 = 4"), std::string::npos) << problem;
  EXPECT_NO_THROW(backend->Compute(chain, 2));
  options.angular_nodes = -1;
  ExpectInputError([&] { MomentBackend::Create("convolution", options); }, "--angular-nodes", "-1");
  options.angular_nodes = 2;
  options.key_prefix = "backends[0].";
  const auto configured = MomentBackend::Create("convolution", options);
  ExpectInputError([&] { configured->Compute(chain, 4); }, "backends[0].angular_nodes", "2");
}

TEST(BackendOptions, ChainWithoutAJointCutRuleIsRejected) {
  const auto backend = MomentBackend::Create("cut-joint:4");
  ExpectInputError([&] { backend->Compute(ResolveRobot("planar-7"), 2); }, "--backend", "cut-joint:4");
}

TEST(BackendOptions, EveryNewBackendIsListed) {
  const std::vector<std::string> names = MomentBackend::Names();
  for (const std::string name : {"gauss-legendre:m", "cut:K", "cut-joint:K", "convolution"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
}

}  // namespace
}  // namespace wsd
