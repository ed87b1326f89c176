// `wsd density` through the real binary: bad options exit with code 2, one line on stderr naming
// the flag and the value, and leave no output file; a good run writes a valid mixture whose
// held-out log-likelihood is checked against independent bounds. (The density command reads no
// mixture JSON; bad mixture files are library tests in tests/gmm/gaussian_mixture_test.cc.)
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"
#include "wsd/gmm/gaussian_mixture.h"

namespace {

using wsd::cli_test::CliFixture;
using wsd::cli_test::Outcome;
using wsd::cli_test::RunWsd;

// The value of a `name value` metrics line, NaN if absent.
double Metric(const std::string& output, const std::string& name) {
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(name + " ", 0) == 0) return std::stod(line.substr(name.size() + 1));
  }
  return NAN;
}

class DensityCliTest : public CliFixture {
 protected:
  DensityCliTest() : CliFixture("wsd_density_cli_") {}
  std::string Out() const { return (dir_ / "mixture.json").string(); }
  // `wsd density ARGUMENTS --out Out()`: the one-line error, and no mixture file written.
  void ExpectBadInput(const std::string& arguments, const std::vector<std::string>& fragments) const {
    CliFixture::ExpectBadInput("density " + arguments + " --out " + Out(), fragments);
    EXPECT_FALSE(std::filesystem::exists(Out())) << arguments;
  }
};

TEST_F(DensityCliTest, UnknownFitterListsTheValidOnes) {
  ExpectBadInput("--robot ur10e --fitter levmar", {"--fitter", "levmar", "unknown fitter", "ceres", "ceres:dogleg",
                                                   "nlopt:LD_SLSQP", "nlopt:LN_BOBYQA"});
}

TEST_F(DensityCliTest, UnknownNloptAlgorithmListsTheValidOnes) {
  ExpectBadInput("--robot ur10e --fitter nlopt:LD_NOPE",
                 {"--fitter", "nlopt:LD_NOPE", "NLopt", "LD_SLSQP", "LN_BOBYQA"});
}

TEST_F(DensityCliTest, BetaOutsideTheOpenUnitInterval) {
  for (const char* beta : {"0", "1", "1.5", "-0.25"}) {
    ExpectBadInput(std::string("--robot ur10e --beta ") + beta, {"--beta", std::string("= ") + beta, "(0, 1)"});
  }
}

TEST_F(DensityCliTest, DepthZero) { ExpectBadInput("--robot ur10e --depth 0", {"--depth", "= 0", "from 1 to 4"}); }

TEST_F(DensityCliTest, IntegerOutOfRangeIsNotWrappedAround) {
  ExpectBadInput("--robot ur10e --depth 4294967297", {"--depth", "4294967297", "from 1 to 4"});
  ExpectBadInput("--robot ur10e --metrics --reference-samples 1e12", {"--reference-samples", "1000000000000"});
}

TEST_F(DensityCliTest, FlatWorkspaceHasNoDensity) {
  // Every α = 0: the end effector stays on one plane, so the 3-D workspace is degenerate.
  const std::string robot = Write("flat.yaml",
                                  "name: flat\nconvention: dh\njoints:\n"
                                  "  - {d: 0.1, a: 0.5}\n  - {a: 0.4}\n");
  for (const char* method : {"agm-hom", "gaussian", "em"})
    ExpectBadInput("--robot " + robot + " --method " + method, {"--robot", "flat", "degenerate"});
}

TEST_F(DensityCliTest, RobotNameWithQuotesIsValidJson) {
  const std::string robot = Write("arm.yaml",
                                  "name: 'my \"arm\"'\nconvention: dh\njoints:\n"
                                  "  - {d: 0.1, a: 0.5, alpha: 90}\n  - {a: 0.4}\n");
  const Outcome outcome = RunWsd("density --robot " + robot + " --method gaussian --out " + Out());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  std::ifstream in(Out());
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NO_THROW(wsd::GaussianMixture::FromJson(text.str(), Out()));
  EXPECT_NE(text.str().find("my \\\"arm\\\""), std::string::npos) << text.str();
}

// An option that would be ignored is refused: the metrics' options without --metrics, maxent's
// --samples and --seed with moments that are not Monte Carlo.
TEST_F(DensityCliTest, OptionsThatWouldBeIgnoredAreRefused) {
  ExpectBadInput("--robot planar-3 --method gaussian --grid-cells 16", {"--grid-cells", "16", "--metrics"});
  ExpectBadInput("--robot planar-3 --method gaussian --reference-samples 10", {"--reference-samples", "--metrics"});
  ExpectBadInput("--robot planar-3 --method maxent --samples 100", {"--samples", "100", "maxent", "ignored"});
  ExpectBadInput("--robot planar-3 --method maxent --seed 5", {"--seed", "5", "maxent", "ignored"});
  EXPECT_EQ(
      RunWsd("density --robot planar-3 --method maxent --moments monte-carlo --samples 1000 --seed 5", false).exit_code,
      0);
}

// An option shared by several methods with different defaults names each default (the help
// gave maxent's --order default as agm-hom's 4 and its --cells as the histogram's 32).
TEST_F(DensityCliTest, HelpNamesEachMethodsDefaultOfASharedOption) {
  const Outcome help = RunWsd("density --help", false);
  ASSERT_EQ(help.exit_code, 0) << help.output;
  auto line_of = [&](const std::string& flag) {
    const size_t at = help.output.find("\n  " + flag + " ");
    return at == std::string::npos ? std::string() : help.output.substr(at, help.output.find('\n', at + 1) - at);
  };
  EXPECT_NE(line_of("--order").find("maxent 8"), std::string::npos) << line_of("--order");
  EXPECT_NE(line_of("--order").find("agm-hom 4"), std::string::npos) << line_of("--order");
  EXPECT_NE(line_of("--cells").find("maxent 0"), std::string::npos) << line_of("--cells");
  EXPECT_NE(line_of("--cells").find("histogram 32"), std::string::npos) << line_of("--cells");
}

// In a density experiment too: an option of a methods entry that none of its runs uses is
// refused (maxent's samples with exact moments), one that some of its runs use is not.
TEST_F(DensityCliTest, AConfigOptionNoRunUsesIsRefused) {
  const std::string head = "kind: density\nrobots: [planar-2]\nreference_samples: 1000\nmethods: ";
  ExpectBadRunConfig("ignored.yaml", head + "[{name: maxent, order: 2, samples: 1000}]\n",
                     {"methods[0].samples", "1000", "none of this entry's runs"});
  const Outcome listed =
      RunWsd("run " +
                 Write("some.yaml", head + "[{name: maxent, order: 2, moments: [exact, monte-carlo], "
                                           "samples: 1000}]\n") +
                 " --list",
             false);
  EXPECT_EQ(listed.exit_code, 0) << listed.output;
}

TEST_F(DensityCliTest, UnknownMethod) {
  ExpectBadInput("--robot ur10e --method kde", {"--method", "kde", "agm-hom", "gaussian", "batch", "em"});
}

// The single Gaussian has the exact mean μ and covariance Σ, so its expected log-likelihood under
// the true workspace law is −½ (r log 2πe + log |Σ|) whatever that law is (E[(x − μ)ᵀ Σ⁻¹ (x − μ)] = r);
// its held-out value on 2·10⁵ reference samples must agree to sampling error. AGM-HOM (order 4,
// depth 2) must beat it by more than that error: it matches the same two moments and two more orders.
TEST_F(DensityCliTest, AgmHomBeatsTheMomentGaussianOnHeldOutSamples) {
  const std::string common = " --robot ur10e --metrics --reference-samples 200000";
  const std::string gaussian_file = (dir_ / "gaussian.json").string();
  const Outcome gaussian = RunWsd("density --method gaussian --out " + gaussian_file + common, false);
  ASSERT_EQ(gaussian.exit_code, 0) << gaussian.output;
  const wsd::GaussianMixture single = wsd::GaussianMixture::ReadJsonFile(gaussian_file);
  ASSERT_EQ(single.size(), 1);
  const double entropy_bound =
      -0.5 * (3.0 * std::log(2.0 * M_PI * M_E) + std::log(single.component(0).covariance.determinant()));
  const double gaussian_ll = Metric(gaussian.output, "log_likelihood");
  EXPECT_NEAR(gaussian_ll, entropy_bound, 0.01) << gaussian.output;

  const Outcome agm = RunWsd("density --order 4 --depth 2 --fitter ceres --out " + Out() + common, false);
  ASSERT_EQ(agm.exit_code, 0) << agm.output;
  const wsd::GaussianMixture mixture = wsd::GaussianMixture::ReadJsonFile(Out());  // validates the file
  EXPECT_EQ(mixture.size(), 36);
  EXPECT_EQ(Metric(agm.output, "components"), 36.0);
  EXPECT_LT((mixture.Mean() - single.component(0).mean).norm(), 1e-3);
  EXPECT_GT(Metric(agm.output, "log_likelihood"), gaussian_ll + 0.02) << agm.output;
}

}  // namespace
