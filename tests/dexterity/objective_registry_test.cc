// The objective registry (objective_registry.h) over its every entry: the `objectives:` entries of a
// config (list values expanding, each case labelled, bad values one-line errors) and the conformance
// suite of every objective's motion cost against an independent evaluation of its formula.
#include "wsd/dexterity/objective_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../planning/pass_plane.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/rng.h"
#include "wsd/planning/task_plane.h"

namespace wsd {
namespace {

std::vector<ObjectiveSpec> Parse(const std::string& text) {
  return ObjectivesFromConfig(Objectives(), ConfigNode::Parse(text, "plan.yaml"), 0.1);
}

TEST(ObjectivesConfigTest, ListValuesExpandAndEachCaseHasItsLabel) {
  const std::vector<ObjectiveSpec> j2 = Parse("{name: j2, gamma: 0.3, form: [node, integral]}");
  ASSERT_EQ(j2.size(), 2u);
  EXPECT_EQ(j2[0].name, "j2");  // γ = 0.3 and the node form are the defaults
  EXPECT_EQ(j2[0].form, J2Form::kNode);
  EXPECT_EQ(j2[1].name, "j2-integral");
  EXPECT_EQ(j2[1].form, J2Form::kIntegral);
  EXPECT_EQ(j2[1].length_scale, 0.1);  // length_scale 0 (the default): the range
  const std::vector<ObjectiveSpec> gammas = Parse("{name: jm, gamma: [0.5, 1], form: integral, length_scale: 0.2}");
  ASSERT_EQ(gammas.size(), 2u);
  EXPECT_EQ(gammas[0].name, "jm-gamma0.5-integral-length_scale0.2");
  EXPECT_EQ(gammas[0].objective, "jm");
  EXPECT_TRUE(gammas[0].weighted && !gammas[0].weighs_density && gammas[0].field_maker);
  EXPECT_EQ(gammas[0].length_scale, 0.2);
  EXPECT_EQ(gammas[1].gamma, 1.0);
  const std::vector<ObjectiveSpec> j1 = Parse("j1");
  ASSERT_EQ(j1.size(), 1u);
  EXPECT_EQ(j1[0].name, "j1");
  EXPECT_FALSE(j1[0].weighted);
  EXPECT_EQ(Parse("{name: jr}")[0].gamma, 0.3);
}

TEST(ObjectivesConfigTest, BadValuesAndTheOldFormAreOneLineNamingTheKey) {
  EXPECT_THROW(Parse("{name: j2, gamma: 1.5}"), InputError);
  EXPECT_THROW(Parse("{name: jm, gamma: -0.1}"), InputError);
  EXPECT_THROW(Parse("{name: j3}"), InputError);
  EXPECT_THROW(Parse("{name: jr, form: edge}"), InputError);
  EXPECT_THROW(Parse("{name: j1, gamma: 0.3}"), InputError);  // j1 has no options
  EXPECT_THROW(Parse("{name: j2, length_scale: -1}"), InputError);
  try {
    Parse("{name: j2, gamma: 2}");
    ADD_FAILURE() << "gamma = 2 must be rejected";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "plan.yaml");
    EXPECT_EQ(error.value(), "2");
    EXPECT_NE(std::string(error.what()).find("gamma"), std::string::npos);
  }
  try {
    Parse("{name: j2-node, cost: j2, gamma: 0.3}");
    ADD_FAILURE() << "the old form must be rejected";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "cost");
    EXPECT_NE(std::string(error.what()).find("{name: j2"), std::string::npos) << error.what();
  }
}

// The conformance suite of the objective registry: every entry, in each form it has, on motions of
// the PASS plane, against an independent evaluation of its formula (objectives.h) with a field f of
// closed form (−log f = ‖x − c‖² / 0.5, floored at 0 by f ≤ 1) standing for p̃ or m̃; the cost is ≥ 0
// and at least HeuristicWeight() × J1 (the admissible heuristics), and it is the same both ways
// exactly when Symmetric() says so.
class ObjectiveConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(ObjectiveConformance, CostMatchesItsFormulaAndItsDeclaredProperties) {
  const Eigen::Vector2d centre(0.6, 0.2);
  auto minus_log = [&](const Eigen::Vector3d& x) { return (x.head<2>() - centre).squaredNorm() / 0.5; };
  auto field = std::make_shared<NormalisedField>(
      std::make_shared<FunctionField>([&](const Eigen::Vector3d& x) { return -minus_log(x); }), 0.0);
  const TaskPlaneModel plane = PassPlane();
  const EntrySpec* entry = Objectives().Select(GetParam()).entry;
  std::vector<std::string> forms = {"node"};
  for (const OptionSpec& option : entry->options)
    if (option.name == "form") forms = option.choices;
  Xoshiro256 rng(11);
  int checked = 0;
  for (const std::string& form : forms) {
    OptionValues given;
    if (!entry->options.empty()) {
      given.Set("form", form);
      given.Set("gamma", 0.4);
    }
    ObjectiveSpec spec = MakeObjective(Objectives(), Objectives().Select(GetParam(), given), 0.1);
    EXPECT_EQ(spec.name.rfind(GetParam(), 0), 0u) << spec.name;
    if (spec.field_maker) spec.measure = field;
    for (int trial = 0; trial < 40; ++trial) {
      const PolarState a{plane.start().psi + 6.0 * rng.Uniform(), 0.5 + 0.7 * rng.Uniform()};
      const PolarState b{a.psi + 0.2 * (rng.Uniform() - 0.5), a.rho + 0.1 * (rng.Uniform() - 0.5)};
      std::vector<MotionSample> samples;
      if (!plane.SampleMotion(a, b, &samples)) continue;
      ++checked;
      double joints = 0.0, integral = 0.0;
      for (size_t k = 1; k < samples.size(); ++k) {
        joints += (samples[k].joints - samples[k - 1].joints).norm();
        integral += 0.5 * (minus_log(samples[k - 1].point) + minus_log(samples[k].point)) *
                    (samples[k].point - samples[k - 1].point).norm();
      }
      double expected = joints;
      if (spec.weighted) {
        const double term = form == "node" ? minus_log(samples.back().point) : integral / 0.1;
        expected = 0.4 * joints + 0.6 * term;
      }
      const double cost = MotionCost(spec, field.get(), samples);
      EXPECT_NEAR(cost, expected, 1e-12 * std::max(1.0, expected)) << spec.name;
      EXPECT_GE(cost, 0.0);
      EXPECT_GE(cost, spec.HeuristicWeight() * joints * (1.0 - 1e-12)) << spec.name;
      const std::vector<MotionSample> back(samples.rbegin(), samples.rend());
      const double reversed = MotionCost(spec, field.get(), back);
      if (spec.Symmetric()) {
        EXPECT_NEAR(reversed, cost, 1e-12 * std::max(1.0, cost)) << spec.name;
      } else if (std::abs(minus_log(samples.front().point) - minus_log(samples.back().point)) > 1e-6) {
        EXPECT_GT(std::abs(reversed - cost), 1e-9) << spec.name << " claims a direction";
      }
    }
  }
  EXPECT_GT(checked, 20);
}

INSTANTIATE_TEST_SUITE_P(EveryObjective, ObjectiveConformance, ::testing::ValuesIn(Objectives().Names()));

TEST(ObjectiveRegistryTest, HoldsTheFourObjectives) {
  EXPECT_EQ(Objectives().Names(), (std::vector<std::string>{"j1", "j2", "jm", "jr"}));
}

}  // namespace
}  // namespace wsd
