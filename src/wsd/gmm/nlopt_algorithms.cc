#include "wsd/gmm/nlopt_algorithms.h"

#include <nlopt.h>

namespace wsd {

const std::vector<NloptAlgorithm>& NloptAlgorithms() {
  static const std::vector<NloptAlgorithm> algorithms = {
      {"LD_SLSQP", NLOPT_LD_SLSQP},
      {"LD_LBFGS", NLOPT_LD_LBFGS},
      {"LD_MMA", NLOPT_LD_MMA},
      {"LD_CCSAQ", NLOPT_LD_CCSAQ},
      {"LD_TNEWTON_PRECOND_RESTART", NLOPT_LD_TNEWTON_PRECOND_RESTART},
      {"LD_VAR2", NLOPT_LD_VAR2},
      {"LN_BOBYQA", NLOPT_LN_BOBYQA},
      {"LN_NEWUOA", NLOPT_LN_NEWUOA},
      {"LN_COBYLA", NLOPT_LN_COBYLA},
      {"LN_SBPLX", NLOPT_LN_SBPLX},
      {"LN_NELDERMEAD", NLOPT_LN_NELDERMEAD},
      {"LN_PRAXIS", NLOPT_LN_PRAXIS},
  };
  return algorithms;
}

const NloptAlgorithm* FindNloptAlgorithm(const std::string& name) {
  for (const NloptAlgorithm& algorithm : NloptAlgorithms())
    if (name == algorithm.name) return &algorithm;
  return nullptr;
}

}  // namespace wsd
