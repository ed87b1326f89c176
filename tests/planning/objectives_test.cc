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

// A field objective that weighs its own `measure` (as jm and jr do), γ = 0.3, node form.
ObjectiveSpec OwnFieldObjective(const std::string& name) {
  ObjectiveSpec spec = DensityObjective(0.3, J2Form::kNode, 0.1);
  spec.name = spec.objective = name;
  spec.weighs_density = false;
  return spec;
}

TEST(ObjectivesTest, J2WithAConstantDensityIsGammaTimesJ1) {
  auto constant = std::make_shared<FunctionField>([](const Eigen::Vector3d&) { return -2.0; });
  const NormalisedField density(constant, -2.0);  // p̃ = 1 everywhere
  const TaskPlaneModel plane = PassPlane();
  std::vector<MotionSample> samples;
  ASSERT_TRUE(plane.SampleMotion(plane.start(), {plane.start().psi + 0.08, plane.start().rho - 0.05}, &samples));
  ObjectiveSpec j1, j2 = DensityObjective(0.3, J2Form::kNode, 0.1);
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
  for (const char* name : {"jm", "jr"}) {
    ObjectiveSpec spec = OwnFieldObjective(name);
    spec.measure = std::make_shared<NormalisedField>(
        std::make_shared<FunctionField>([](const Eigen::Vector3d&) { return std::log(0.37); }), std::log(0.37));
    for (double gamma : {0.0, 0.3, 1.0}) {
      spec.gamma = gamma;
      for (J2Form form : {J2Form::kNode, J2Form::kIntegral}) {
        spec.form = form;
        EXPECT_EQ(MotionCost(spec, &bump, samples), gamma * j1) << name;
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
  ObjectiveSpec spec = OwnFieldObjective("jr");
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
  ObjectiveSpec j2 = DensityObjective(0.3, J2Form::kNode, 0.1);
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
    for (const char* name : {"jm", "jr"}) {
      // A measure whose maximum the normalisation underestimates (log max 0 < log m here): the clamp
      // keeps −log m̃ ≥ 0.
      ObjectiveSpec dexterity = j2;
      dexterity.objective = name;
      dexterity.weighs_density = false;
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
  ObjectiveSpec j2 = DensityObjective(0.3, J2Form::kIntegral, 0.1);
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

}  // namespace
}  // namespace wsd
