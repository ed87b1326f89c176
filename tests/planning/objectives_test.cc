// The costs of objectives.h against closed forms and their defining properties.
#include "wsd/planning/objectives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "pass_plane.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/rng.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/planning/task_plane.h"

namespace wsd {
namespace {

// A Gaussian bump in the plane, log p̃ ≤ 0 with its maximum 0 at (0.6, 0).
NormalisedField Bump() {
  auto field = std::make_shared<FunctionField>(
      [](const Eigen::Vector3d& x) { return -0.5 * ((x.head<2>() - Eigen::Vector2d(0.6, 0.0)) / 0.3).squaredNorm(); });
  return NormalisedField(field, 0.0);
}

TEST(ObjectivesTest, J2WithAConstantDensityIsGammaTimesJ1) {
  auto constant = std::make_shared<FunctionField>([](const Eigen::Vector3d&) { return -2.0; });
  const NormalisedField density(constant, -2.0);  // p̃ = 1 everywhere
  const TaskPlaneModel plane = PassPlane();
  std::vector<MotionSample> samples;
  ASSERT_TRUE(plane.SampleMotion(plane.start(), {plane.start().psi + 0.08, plane.start().rho - 0.05}, &samples));
  ObjectiveSpec j1, j2;
  j2.kind = CostKind::kJ2;
  for (double gamma : {0.0, 0.3, 1.0}) {
    j2.gamma = gamma;
    for (J2Form form : {J2Form::kNode, J2Form::kIntegral}) {
      j2.form = form;
      EXPECT_NEAR(MotionCost(j2, &density, samples), gamma * MotionCost(j1, nullptr, samples), 1e-12);
    }
  }
}

// jm and jr weigh their own measure field the way j2 weighs p̃: with m̃ = 1 everywhere both forms
// are γ·J1 exactly (the measure term vanishes), whatever density is passed beside them.
TEST(ObjectivesTest, DexterityCostsWithAConstantMeasureAreGammaTimesJ1) {
  const NormalisedField bump = Bump();
  const TaskPlaneModel plane = PassPlane();
  std::vector<MotionSample> samples;
  ASSERT_TRUE(plane.SampleMotion(plane.start(), {plane.start().psi + 0.08, plane.start().rho - 0.05}, &samples));
  const double j1 = JointDistance(samples);
  for (CostKind kind : {CostKind::kJm, CostKind::kJr}) {
    ObjectiveSpec spec;
    spec.kind = kind;
    spec.measure = std::make_shared<NormalisedField>(
        std::make_shared<FunctionField>([](const Eigen::Vector3d&) { return std::log(0.37); }), std::log(0.37));
    for (double gamma : {0.0, 0.3, 1.0}) {
      spec.gamma = gamma;
      for (J2Form form : {J2Form::kNode, J2Form::kIntegral}) {
        spec.form = form;
        EXPECT_EQ(MotionCost(spec, &bump, samples), gamma * j1) << CostKindName(kind);
      }
    }
  }
}

// The measure term of jm and jr against an independent sum: node form −log m̃ at the motion's end,
// integral form the trapezoid rule over the samples' task-space steps, both with m̃ = m / max m.
TEST(ObjectivesTest, DexterityCostsWeighTheirMeasureNotTheDensity) {
  const TaskPlaneModel plane = PassPlane();
  std::vector<MotionSample> samples;
  ASSERT_TRUE(plane.SampleMotion({plane.start().psi + 1.0, 1.0}, {plane.start().psi + 1.12, 0.93}, &samples));
  auto m = [](const Eigen::Vector3d& x) { return 0.2 + 0.5 * x.head<2>().norm(); };  // max 2 (the given log max)
  ObjectiveSpec spec;
  spec.kind = CostKind::kJr;
  spec.gamma = 0.4;
  spec.length_scale = 0.1;
  spec.measure = std::make_shared<NormalisedField>(
      std::make_shared<FunctionField>([&](const Eigen::Vector3d& x) { return std::log(m(x)); }), std::log(2.0));
  const double j1 = JointDistance(samples);
  const double node = -std::log(m(samples.back().point) / 2.0);
  double integral = 0.0;
  for (size_t k = 1; k < samples.size(); ++k) {
    integral += 0.5 * (-std::log(m(samples[k - 1].point) / 2.0) - std::log(m(samples[k].point) / 2.0)) *
                (samples[k].point - samples[k - 1].point).norm();
  }
  const NormalisedField bump = Bump();
  EXPECT_NEAR(MotionCost(spec, &bump, samples), 0.4 * j1 + 0.6 * node, 1e-12);
  spec.form = J2Form::kIntegral;
  EXPECT_NEAR(MotionCost(spec, &bump, samples), 0.4 * j1 + 0.6 * integral / 0.1, 1e-12);
}

TEST(ObjectivesTest, JointDistanceIsTheSumOfJointSteps) {
  std::vector<MotionSample> samples(3);
  samples[0].joints = Eigen::Vector2d(0.0, 0.0);
  samples[1].joints = Eigen::Vector2d(3.0, 4.0);
  samples[2].joints = Eigen::Vector2d(3.0, 5.0);
  EXPECT_DOUBLE_EQ(MotionCost(ObjectiveSpec(), nullptr, samples), 6.0);
}

TEST(ObjectivesTest, CostsAreNonNegative) {
  const NormalisedField density = Bump();
  const TaskPlaneModel plane = PassPlane();
  Xoshiro256 rng(3);
  std::vector<MotionSample> samples;
  ObjectiveSpec j2;
  j2.kind = CostKind::kJ2;
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const PolarState a{plane.start().psi + 6.0 * rng.Uniform(), 0.4 + 0.8 * rng.Uniform()};
    const PolarState b{a.psi + 0.2 * (rng.Uniform() - 0.5), a.rho + 0.1 * (rng.Uniform() - 0.5)};
    if (!plane.SampleMotion(a, b, &samples)) continue;
    ++checked;
    j2.gamma = rng.Uniform();
    for (J2Form form : {J2Form::kNode, J2Form::kIntegral}) {
      j2.form = form;
      EXPECT_GE(MotionCost(j2, &density, samples), 0.0);
    }
    EXPECT_GE(MotionCost(ObjectiveSpec(), nullptr, samples), 0.0);
    for (CostKind kind : {CostKind::kJm, CostKind::kJr}) {
      // A measure whose maximum the normalisation underestimates (log max 0 < log m here): the clamp
      // keeps −log m̃ ≥ 0.
      ObjectiveSpec dexterity = j2;
      dexterity.kind = kind;
      dexterity.measure = std::make_shared<NormalisedField>(
          std::make_shared<FunctionField>([](const Eigen::Vector3d& x) { return 2.0 * x.x(); }), 0.0);
      for (J2Form form : {J2Form::kNode, J2Form::kIntegral}) {
        dexterity.form = form;
        EXPECT_GE(MotionCost(dexterity, nullptr, samples), 0.0);
      }
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(ObjectivesTest, IntegralFormDoesNotChangeWhenAMotionIsSplit) {
  const NormalisedField density = Bump();
  const TaskPlaneModel plane = PassPlane();
  ObjectiveSpec j2;
  j2.kind = CostKind::kJ2;
  j2.gamma = 0.3;
  j2.form = J2Form::kIntegral;
  const PolarState a{plane.start().psi + 1.0, 1.0}, b{plane.start().psi + 1.16, 0.9};
  for (double split : {0.5, 0.37}) {
    const PolarState m{a.psi + split * (b.psi - a.psi), a.rho + split * (b.rho - a.rho)};
    std::vector<MotionSample> whole, first, second;
    ASSERT_TRUE(plane.SampleMotion(a, b, &whole));
    ASSERT_TRUE(plane.SampleMotion(a, m, &first));
    ASSERT_TRUE(plane.SampleMotion(m, b, &second));
    const double parts = MotionCost(j2, &density, first) + MotionCost(j2, &density, second);
    // Equal up to the trapezoid rule's O(h²) error at h ≤ 0.01 m.
    EXPECT_NEAR(parts, MotionCost(j2, &density, whole), 1e-4 * parts) << split;
  }
  // The node form, by contrast, charges one node per motion, so splitting adds a density term.
  j2.form = J2Form::kNode;
  std::vector<MotionSample> whole, first, second;
  const PolarState m{0.5 * (a.psi + b.psi), 0.5 * (a.rho + b.rho)};
  plane.SampleMotion(a, b, &whole);
  plane.SampleMotion(a, m, &first);
  plane.SampleMotion(m, b, &second);
  EXPECT_GT(MotionCost(j2, &density, first) + MotionCost(j2, &density, second), MotionCost(j2, &density, whole) + 1e-3);
}

std::vector<ObjectiveSpec> Parse(const std::string& text) {
  return ObjectivesFromConfig(ConfigNode::Parse(text, "plan.yaml"), 0.1);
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
  EXPECT_EQ(gammas[0].kind, CostKind::kJm);
  EXPECT_EQ(gammas[0].length_scale, 0.2);
  EXPECT_EQ(gammas[1].gamma, 1.0);
  const std::vector<ObjectiveSpec> j1 = Parse("j1");
  ASSERT_EQ(j1.size(), 1u);
  EXPECT_EQ(j1[0].name, "j1");
  EXPECT_EQ(j1[0].kind, CostKind::kJ1);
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
    ObjectiveSpec spec = MakeObjective(Objectives().Select(GetParam(), given), 0.1);
    EXPECT_EQ(spec.name.rfind(GetParam(), 0), 0u) << spec.name;
    if (spec.kind == CostKind::kJm || spec.kind == CostKind::kJr) spec.measure = field;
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
      if (spec.kind != CostKind::kJ1) {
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
