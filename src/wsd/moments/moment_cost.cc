#include "wsd/moments/moment_cost.h"

#include <algorithm>
#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/core/monomials.h"
#include "wsd/moments/convolution_backend.h"

namespace wsd {
namespace {

constexpr double kChunk = 65536.0;             // samples per Monte Carlo chunk (monte_carlo_backend.cc)
constexpr double kWeightedRulePart = 16384.0;  // nodes per independently summed part (weighted_rule.cc)

// The option that drives a back end's cost, if any.
std::string CostOption(const Selection& selection) {
  if (selection.entry->name == "monte-carlo") return "samples";
  if (selection.entry->name == "convolution") return "cells";
  return "";
}

}  // namespace

ResourceEstimate SampleWorkspaceCost(const Chain& chain, double samples) {
  return {8.0 * samples * chain.task_dim(), samples * 40.0 * chain.dof()};
}

ResourceEstimate EstimateMomentCost(const Selection& selection, const Chain& chain, int order) {
  const int r = chain.task_dim(), n = chain.dof();
  const double basis = Binomial(order + r, r);
  const OptionValues& options = selection.options;
  if (selection.entry->name == "monte-carlo") {
    const double samples = static_cast<double>(options.Int("samples"));
    const double chunks = std::ceil(samples / kChunk);
    return {16.0 * chunks * basis, samples * (40.0 * n + 4.0 * basis)};
  }
  if (selection.entry->name == "gauss-legendre" && options.Text("weight") != "none") {
    const double nodes = std::pow(static_cast<double>(options.Int("m")), n);  // the tensor rule
    return {8.0 * basis * std::ceil(nodes / kWeightedRulePart), nodes * (60.0 * n + 4.0 * basis)};
  }
  if (selection.entry->name == "convolution") {
    const double cells_per_axis = static_cast<double>(options.Int("cells"));
    const double cells = std::pow(cells_per_axis, r);
    const double given_nodes = static_cast<double>(options.Int("angular_nodes"));
    const double nodes = given_nodes > 0 ? given_nodes : std::max(order + 1.0, 2.0 * cells_per_axis);
    // The double grid, the partial fixed-point grids and the occupied cells' point list: a bound
    // that does not depend on the machine or the thread count, so neither decides a refusal.
    return {(8.0 * (1 + kMaxConvolutionPartialGrids) + 32.0) * cells, n * nodes * cells};
  }
  return {8.0 * basis * basis, n * basis * basis};
}

void CheckMomentCost(const Selection& selection, const OptionOrigin& origin, const Chain& chain, int order) {
  const std::string option = CostOption(selection);
  CheckResources(EstimateMomentCost(selection, chain, order), origin.source,
                 option.empty() ? origin.name_key : origin.Key(option),
                 option.empty() ? selection.name : selection.options.Format(option),
                 selection.name + " moments of " + chain.name() + " to order " + std::to_string(order));
}

}  // namespace wsd
