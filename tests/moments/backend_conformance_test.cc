// One conformance suite over every moment back end of the factory (MomentBackend::Names()): each
// converges to `exact` as its resolution grows. A back end without a ladder here fails the suite,
// so a new back end cannot join the factory untested.
//
// Problem: order 4 on `ur10e` and on `planar-3`, both with joint limits ±45° (full ±180° joints,
// where low-order CUT does not converge, are pinned in cut_range_test.cc); error = max over orders 1 … 4 of
// MaxRelativeErrorPerOrder against `exact`. Bounds:
//  - exact: 1e-13 (rounding);
//  - monte-carlo: every moment within 5 standard errors (a z-score bound; 5σ over ~35 moments
//    fails with probability < 1e-4 for a Gaussian estimate) at N = 10⁴ and 10⁵;
//  - quadrature: the error falls at every step of the ladder and ends below its bound —
//    gauss-legendre:2, 4, 8, 16 → 1e-13; cut:4, 6, 8 → 1e-4; cut-joint:4, 6 → 5e-2 (a degree-7
//    rule in 6 dimensions over ±45° joints);
//  - convolution: 1e-2 at 64 cells per axis;
//    the error falls at every refinement of the grid (16, 32, 64 cells per axis),
//    at least by 2.5× per halving of the cell size on the planar chain (O(h²)), and the mean is
//    exact to 1e-12 at every resolution (cloud-in-cell deposits conserve mass and mean).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {
namespace {

Chain WithQuarterLimits(const Chain& chain) {
  return chain.WithLimits(std::vector<std::pair<double, double>>(chain.dof(), {-M_PI / 4, M_PI / 4}));
}

double MaxError(const MomentSet& estimate, const MomentSet& reference) {
  const std::vector<double> errors = MaxRelativeErrorPerOrder(estimate, reference);
  return *std::max_element(errors.begin(), errors.end());
}

struct Rung {
  std::string name;
  OptionValues options;
};

// The resolution ladder of a back end (by its placeholder name) and the bound at its top.
struct Ladder {
  std::vector<Rung> rungs;
  double final_bound = 0.0;
  bool found = false;
};

Ladder LadderFor(const std::string& placeholder) {
  Ladder ladder;
  ladder.found = true;
  const OptionValues options;
  if (placeholder == "exact") {
    ladder = {{{"exact", options}}, 1e-13, true};
  } else if (placeholder == "gauss-legendre:m") {
    for (int m : {2, 4, 8, 16}) ladder.rungs.push_back({"gauss-legendre:" + std::to_string(m), options});
    ladder.final_bound = 1e-13;
  } else if (placeholder == "cut:K") {
    for (int k : {4, 6, 8}) ladder.rungs.push_back({"cut:" + std::to_string(k), options});
    ladder.final_bound = 1e-4;
  } else if (placeholder == "cut-joint:K") {
    for (int k : {4, 6}) ladder.rungs.push_back({"cut-joint:" + std::to_string(k), options});
    ladder.final_bound = 5e-2;
  } else if (placeholder == "convolution") {
    for (long long cells : {16, 32, 64}) ladder.rungs.push_back({"convolution", {{"cells", cells}}});
    ladder.final_bound = 1e-2;
  } else {
    ladder.found = placeholder == "monte-carlo";
  }
  return ladder;
}

class BackendConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(BackendConformance, ConvergesToExact) {
  const std::string placeholder = GetParam();
  const auto exact = MomentBackend::Create("exact");
  const int order = 4;
  if (placeholder == "monte-carlo") {
    const Chain chain = WithQuarterLimits(ResolveRobot("ur10e"));
    const MomentSet reference = exact->Compute(chain, order).moments;
    for (long long samples : {10000LL, 100000LL}) {
      const MomentSet estimate =
          MomentBackend::Create("monte-carlo", {{"samples", samples}, {"seed", 7LL}})->Compute(chain, order).moments;
      for (int i = 1; i < reference.size(); ++i)
        EXPECT_LE(std::fabs(estimate.values()[i] - reference.values()[i]), 5.0 * estimate.standard_errors()[i])
            << samples << " samples, moment " << i;
    }
    return;
  }
  const Ladder ladder = LadderFor(placeholder);
  ASSERT_TRUE(ladder.found) << "no conformance ladder for back end " << placeholder;
  for (const Chain& chain : {WithQuarterLimits(ResolveRobot("ur10e")), WithQuarterLimits(ResolveRobot("planar-3"))}) {
    const MomentSet reference = exact->Compute(chain, order).moments;
    double previous = INFINITY;
    for (const Rung& rung : ladder.rungs) {
      const MomentSet estimate = MomentBackend::Create(rung.name, rung.options)->Compute(chain, order).moments;
      const double error = MaxError(estimate, reference);
      SCOPED_TRACE(chain.name() + " " + rung.name + " cells " + rung.options.Format("cells"));
      if (rung.name != "exact") {
        EXPECT_LT(error, previous);
      }
      if (placeholder == "convolution") {
        EXPECT_LT(MaxRelativeErrorPerOrder(estimate, reference)[0], 1e-12);
        if (chain.task_dim() == 2 && std::isfinite(previous)) {
          EXPECT_LT(error * 2.5, previous);
        }
      }
      previous = error;
    }
    EXPECT_LT(previous, ladder.final_bound) << chain.name();
  }
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, BackendConformance, ::testing::ValuesIn(MomentBackend::Names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name;
                           for (char c : info.param) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

}  // namespace
}  // namespace wsd
