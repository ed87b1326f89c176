// The NLopt local optimisers wsd offers, by NLopt's own names: LD_* use the gradient, LN_* see the
// objective only. Used by the moment fit (nlopt_fitter.h: every entry) and by the maximum-entropy
// dual (density/maxent_solver.h: the gradient-based ones). `id` is the nlopt_algorithm value, held
// as an int so that NLopt's header stays behind the family's seam.
#pragma once

#include <string>
#include <vector>

namespace wsd {

struct NloptAlgorithm {
  const char* name;
  int id;  // nlopt_algorithm
  bool gradient_based() const { return name[1] == 'D'; }
};

// LD_SLSQP, LD_LBFGS, LD_MMA, LD_CCSAQ, LD_TNEWTON_PRECOND_RESTART, LD_VAR2, LN_BOBYQA, LN_NEWUOA,
// LN_COBYLA, LN_SBPLX, LN_NELDERMEAD, LN_PRAXIS.
const std::vector<NloptAlgorithm>& NloptAlgorithms();
// The entry named `name`, nullptr when there is none.
const NloptAlgorithm* FindNloptAlgorithm(const std::string& name);

}  // namespace wsd
