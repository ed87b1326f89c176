#include "wsd/density/density_method.h"

#include <Eigen/Eigenvalues>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/density/agm_hom_method.h"
#include "wsd/density/batch_method.h"
#include "wsd/density/em_method.h"
#include "wsd/density/gaussian_method.h"
#include "wsd/density/histogram_method.h"
#include "wsd/density/maxent_method.h"
#include "wsd/moments/moment_recursion.h"

namespace wsd {

OptionSpec SamplesOption(double highest, const std::string& help) {
  return {"samples", OptionType::kInteger, "200000", 1, highest, {}, help};
}

OptionSpec SeedOption(const std::string& help) { return {"seed", OptionType::kInteger, "1", 0, 9.2e18, {}, help}; }

const Registry<DensityMethod>& DensityMethods() {
  // The registration list: one line per method.
  static const Registry<DensityMethod> registry("density method", {AgmHomMethod(), GaussianMethod(), BatchMethod(),
                                                                   EmMethod(), HistogramMethod(), MaxEntMethod()});
  return registry;
}

void RequireSpatialWorkspace(const Chain& chain, const std::string& source, const std::string& key) {
  // Standardising a workspace flat along some direction would divide by a rounding-level variance.
  const MomentSet second = ChainMoments(chain, 2, UniformCharacteristics(chain, 2));
  const Eigen::VectorXd variances = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(second.Covariance()).eigenvalues();
  if (!(variances.minCoeff() > 1e-10 * variances.sum())) {
    throw InputError(source, key, chain.name(),
                     "the workspace is degenerate (its covariance has an eigenvalue " + ToText(variances.minCoeff()) +
                         " m², flat along some direction): it has no density in " + std::to_string(chain.task_dim()) +
                         "-D");
  }
}

std::unique_ptr<DensityMethod> CreateDensityMethod(const Chain& chain, const std::string& name,
                                                   const OptionValues& options) {
  std::unique_ptr<DensityMethod> method = DensityMethods().Create(DensityMethods().Select(name, options));
  method->Validate(chain);
  return method;
}

std::unique_ptr<DensityMethod> DensityMethodFromConfig(const ConfigNode& node, const Chain& chain) {
  if (!node.IsNull() && !node.IsMap()) node.Fail("density is a map {method: NAME, options...}");
  const std::string prefix = node.path().empty() ? "" : node.path() + ".";
  const OptionOrigin origin{node.source(), prefix + "method", prefix};
  const std::string name = node.Has("method") ? node["method"].AsString() : "agm-hom";
  std::vector<Selection> cases;
  if (node.IsNull()) {
    cases.push_back(DensityMethods().Select(name));
  } else {
    cases = DensityMethods().ExpandOptions(name, node, {"method"}, origin);
  }
  if (cases.size() != 1) node.Fail("one density: a list of option values is for experiments");
  std::unique_ptr<DensityMethod> method = DensityMethods().Create(cases.front());
  try {
    method->Validate(chain);
  } catch (const InputError& error) {
    RethrowLocated(error, origin);
  }
  return method;
}

}  // namespace wsd
