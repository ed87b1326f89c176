// Same inputs and seed, same bits, whatever the thread count: every moment back end of the
// registry (MomentBackends(): each entry, and each choice of its text options) on a spatial and a
// planar chain, and every density method (DensityMethods()) on ur10e, run
// with WSD_THREADS = 1, 2 and 3 (parallel.h reads it at every ParallelFor) and compared bit for bit.
// Work sizes are picked so that every parallel loop has several chunks: Monte Carlo and EM samples
// span several chunks of their samplers and of the E-step.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "wsd/density/density_method.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {
namespace {

constexpr int kThreadCounts[] = {1, 2, 3};

// Calls `run` with WSD_THREADS = threads, then restores the previous setting.
template <typename Run>
auto WithThreads(int threads, Run run) {
  const char* previous = std::getenv("WSD_THREADS");
  const std::string saved = previous != nullptr ? previous : "";
  setenv("WSD_THREADS", std::to_string(threads).c_str(), 1);
  auto result = run();
  if (previous != nullptr) {
    setenv("WSD_THREADS", saved.c_str(), 1);
  } else {
    unsetenv("WSD_THREADS");
  }
  return result;
}

// True when both hold the same doubles bit for bit (NaN payloads and signed zeros included).
bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

std::vector<double> Flatten(const MomentResult& result) {
  std::vector<double> values(result.moments.values().data(),
                             result.moments.values().data() + result.moments.values().size());
  values.insert(values.end(), result.moments.standard_errors().data(),
                result.moments.standard_errors().data() + result.moments.standard_errors().size());
  values.push_back(static_cast<double>(result.evaluations));
  return values;
}

std::vector<double> Flatten(const GaussianMixture& mixture) {
  std::vector<double> values;
  for (const GaussianComponent& c : mixture.components()) {
    values.push_back(c.weight);
    values.insert(values.end(), c.mean.data(), c.mean.data() + c.mean.size());
    values.insert(values.end(), c.covariance.data(), c.covariance.data() + c.covariance.size());
  }
  return values;
}

struct Case {
  std::string name;
  OptionValues options;
};

// One case per registry entry — the entry itself, or with its first parameter choice (3 for an
// integer parameter without choices: "gauss-legendre:3") — and one more per further choice of a
// text option (monte-carlo's sampler: pseudo and sobol). Small work, but several parallel chunks:
// 150000 Monte Carlo samples (3 chunks of 2^16), 16 grid cells per axis; other options at their
// defaults.
std::vector<Case> EveryBackend() {
  std::vector<Case> cases;
  for (const EntrySpec& spec : MomentBackends().specs()) {
    Case base{spec.name, {}};
    if (!spec.parameter.name.empty()) {
      base.name += ":" + (spec.parameter.choices.empty() ? std::string("3") : spec.parameter.choices.front());
    }
    for (const OptionSpec& option : spec.options) {
      if (option.name == "samples") base.options.Set("samples", 150000LL);
      if (option.name == "cells") base.options.Set("cells", 16LL);
    }
    cases.push_back(base);
    for (const OptionSpec& option : spec.options) {
      if (option.type != OptionType::kText) continue;
      for (const std::string& choice : option.choices) {
        if (choice == option.fallback) continue;
        Case variant = base;
        variant.options.Set(option.name, choice);
        cases.push_back(variant);
      }
    }
  }
  return cases;
}

TEST(ThreadDeterminismTest, EveryMomentBackendGivesTheSameBitsOnAnyThreadCount) {
  const std::vector<Case> cases = EveryBackend();
  ASSERT_GE(cases.size(), MomentBackends().specs().size());
  for (const char* robot : {"ur10e", "planar-3"}) {
    const Chain chain = ResolveRobot(robot);
    for (const Case& item : cases) {
      SCOPED_TRACE(std::string(robot) + " " + item.name + " " + item.options.Format("sampler"));
      const auto backend = MomentBackend::Create(item.name, item.options);
      std::vector<double> reference;
      for (int threads : kThreadCounts) {
        const std::vector<double> result = WithThreads(threads, [&] { return Flatten(backend->Compute(chain, 4)); });
        if (reference.empty()) reference = result;
        EXPECT_TRUE(SameBits(result, reference)) << threads << " threads";
      }
    }
  }
}

TEST(ThreadDeterminismTest, EveryDensityMethodGivesTheSameBitsOnAnyThreadCount) {
  const Chain chain = ResolveRobot("ur10e");
  const Eigen::MatrixXd probe = SampleWorkspace(chain, 1000, 17);  // where a method without a mixture is compared
  for (const std::string& name : DensityMethods().Names()) {
    SCOPED_TRACE(name);
    OptionValues options;
    if (name == "agm-hom") options = {{"depth", 1LL}};  // 6 components
    // em: 3 sampler chunks, 18 E-step chunks; histogram: 3 sampler chunks.
    if (name == "em") options = {{"components", 4LL}, {"samples", 140000LL}, {"seed", 3LL}};
    if (name == "histogram") options = {{"cells", 8LL}, {"samples", 140000LL}, {"seed", 5LL}};
    // maxent from Monte Carlo moments: 3 sampler chunks feed the dual.
    if (name == "maxent") options = {{"order", 6LL}, {"moments", std::string("monte-carlo")}, {"samples", 140000LL}};
    const auto method = DensityMethods().Create(DensityMethods().Select(name, options));
    std::vector<double> reference;
    for (int threads : kThreadCounts) {
      const std::vector<double> result = WithThreads(threads, [&] {
        const DensityEstimate estimate = method->Estimate(chain, nullptr);
        if (estimate.density->mixture() != nullptr) return Flatten(*estimate.density->mixture());
        const Eigen::VectorXd logs = estimate.density->LogDensities(probe);
        return std::vector<double>(logs.data(), logs.data() + logs.size());
      });
      ASSERT_FALSE(result.empty());
      if (reference.empty()) reference = result;
      EXPECT_TRUE(SameBits(result, reference)) << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace wsd
