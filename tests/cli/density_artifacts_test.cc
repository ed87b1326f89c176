// The density kind's `artifacts:` (mixture_<run>.json, split_<run>.json, samples_<run>.csv, the
// files the Fig. 2 script draws) through the real binary, checked against closed forms for the
// planar 2-link chain with links of 0.5 m and θ ~ U(±180°)²: mean 0 and covariance
// Σ = (0.5² + 0.5²)/2 · I = 0.25 I; the split of N(0, Σ) into 2r = 4 children (β = 0.5) has
// weights 1/4, means ±β√r·0.5·e_j and covariance (1 − β²) Σ; every sample lies in the unit disc.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"
#include "wsd/gmm/gaussian_mixture.h"

namespace {

using wsd::GaussianMixture;
using wsd::cli_test::CliFixture;
using wsd::cli_test::Outcome;
using wsd::cli_test::RunWsd;

constexpr int kSamples = 20000;

const char* kConfig =
    "kind: density\nname: fig2\nrobots: [planar-2]\nreference_samples: 20000\ngrid_cells: 8\nseed: 1\n"
    "methods: [{name: agm-hom, order: 4, depth: 1, beta: 0.5, fitter: ceres}, gaussian]\n";

class DensityArtifactsTest : public CliFixture {
 protected:
  DensityArtifactsTest() : CliFixture("wsd_density_artifacts_") {}
  std::string Out() const { return (dir_ / "out").string(); }
};

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_F(DensityArtifactsTest, MixturesSplitAndSamplesMatchTheClosedForms) {
  const std::string config = Write(
      "fig2.yaml", std::string(kConfig) + "artifacts: {mixtures: true, samples: " + std::to_string(kSamples) + "}\n");
  const Outcome outcome = RunWsd("run " + config + " --out " + Out());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;

  // Run 0: AGM-HOM; its initial split is the split of the moment Gaussian.
  const GaussianMixture split = GaussianMixture::ReadJsonFile(Out() + "/split_0.json");
  ASSERT_EQ(split.size(), 4);
  const double offset = 0.5 * std::sqrt(2.0) * 0.5;
  int found = 0;
  for (const auto& c : split.components()) {
    EXPECT_NEAR(c.weight, 0.25, 1e-12);
    EXPECT_NEAR(c.covariance(0, 0), 0.75 * 0.25, 1e-12);
    EXPECT_NEAR(c.covariance(1, 1), 0.75 * 0.25, 1e-12);
    EXPECT_NEAR(c.covariance(0, 1), 0.0, 1e-12);
    const double along = std::max(std::abs(c.mean(0)), std::abs(c.mean(1)));
    const double across = std::min(std::abs(c.mean(0)), std::abs(c.mean(1)));
    EXPECT_NEAR(along, offset, 1e-12);
    EXPECT_NEAR(across, 0.0, 1e-12);
    found += 1 << ((std::abs(c.mean(0)) > std::abs(c.mean(1)) ? 0 : 2) + (c.mean(0) + c.mean(1) > 0 ? 0 : 1));
  }
  EXPECT_EQ(found, 15) << "one child on each side of each axis";
  // The fit keeps orders 1–2: mixture mean 0, covariance 0.25 I.
  const GaussianMixture fitted = GaussianMixture::ReadJsonFile(Out() + "/mixture_0.json");
  EXPECT_EQ(fitted.size(), 4);
  EXPECT_LT(fitted.Mean().norm(), 1e-6);
  EXPECT_LT((fitted.Covariance() - 0.25 * Eigen::Matrix2d::Identity()).norm(), 1e-6);
  // Run 1: the single Gaussian, no split file.
  const GaussianMixture gaussian = GaussianMixture::ReadJsonFile(Out() + "/mixture_1.json");
  ASSERT_EQ(gaussian.size(), 1);
  EXPECT_LT(gaussian.Mean().norm(), 1e-12);
  EXPECT_LT((gaussian.Covariance() - 0.25 * Eigen::Matrix2d::Identity()).norm(), 1e-12);
  EXPECT_FALSE(std::filesystem::exists(Out() + "/split_1.json"));

  // Samples: in the unit disc; mean and E[x²] within 5 standard errors (sd(x) = 0.5, sd(x²) <= 0.5).
  const std::string samples = ReadText(Out() + "/samples_0.csv");
  EXPECT_EQ(samples, ReadText(Out() + "/samples_1.csv")) << "one reference set per robot";
  std::istringstream lines(samples);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "x,y");
  double sum_x = 0, sum_y = 0, sum_xx = 0, sum_yy = 0;
  int count = 0;
  while (std::getline(lines, line)) {
    const size_t comma = line.find(',');
    const double x = std::stod(line.substr(0, comma)), y = std::stod(line.substr(comma + 1));
    EXPECT_LE(x * x + y * y, 1.0 + 1e-12) << line;
    sum_x += x, sum_y += y, sum_xx += x * x, sum_yy += y * y;
    ++count;
  }
  ASSERT_EQ(count, kSamples);
  const double error = 5.0 * 0.5 / std::sqrt(static_cast<double>(kSamples));
  EXPECT_NEAR(sum_x / count, 0.0, error);
  EXPECT_NEAR(sum_y / count, 0.0, error);
  EXPECT_NEAR(sum_xx / count, 0.25, error);
  EXPECT_NEAR(sum_yy / count, 0.25, error);
}

TEST_F(DensityArtifactsTest, NoArtifactsUnlessAskedAndBadValuesAreOneLineErrors) {
  ASSERT_EQ(RunWsd("run " + Write("plain.yaml", kConfig) + " --out " + Out()).exit_code, 0);
  for (const auto& entry : std::filesystem::directory_iterator(Out())) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "rows.csv" || name == "meta.json" || name == ".wsd-owned") << name;
  }
  ExpectBadInput("run " + Write("many.yaml", std::string(kConfig) + "artifacts: {samples: 20001}\n") + " --out " +
                     (dir_ / "many").string(),
                 {"many.yaml", "artifacts.samples", "20001", "reference_samples"});
  ExpectBadInput("run " + Write("key.yaml", std::string(kConfig) + "artifacts: {mixture: true}\n") + " --out " +
                     (dir_ / "key").string(),
                 {"key.yaml", "artifacts", "mixture"});
  EXPECT_FALSE(std::filesystem::exists(dir_ / "many"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "key"));
}

TEST_F(DensityArtifactsTest, TheOldPerMethodBlocksNameMethods) {
  const std::string head = "kind: density\nrobots: [planar-2]\nreference_samples: 20000\n";
  for (const char* block : {"agm_hom: {orders: [4], depths: [1], fitters: [ceres]}", "gaussian: true",
                            "batch: {batches: [2]}", "em: {components: [2]}", "histogram: {cells: [4]}"}) {
    const std::string key = std::string(block).substr(0, std::string(block).find(':'));
    ExpectBadInput("run " + Write("old.yaml", head + block + "\n") + " --out " + (dir_ / "old").string(),
                   {"old.yaml", key, "methods:"});
  }
  ExpectBadInput("run " + Write("none.yaml", head) + " --out " + (dir_ / "none").string(), {"none.yaml", "methods"});
  ExpectBadInput(
      "run " + Write("seed.yaml", head + "methods: [{name: em, seed: 3}]\n") + " --out " + (dir_ / "s").string(),
      {"seed.yaml", "methods[0].seed", "experiment's `seed`"});
  EXPECT_FALSE(std::filesystem::exists(dir_ / "old"));
}

}  // namespace
