#include "wsd/kinematics/batch_fk.h"

#include <cmath>

#include "wsd/core/fast_math.h"

namespace wsd {

void BatchPositions(const Chain& chain, const double* theta, int stride, int count, double* __restrict x,
                    double* __restrict y, double* __restrict z) {
  const Eigen::Vector3d& tool = chain.tool();
  for (int s = 0; s < count; ++s) {
    x[s] = tool.x();
    y[s] = tool.y();
    z[s] = chain.convention() == Convention::kDh ? tool.z() : 0.0;
  }
  for (int i = chain.dof() - 1; i >= 0; --i) {
    const Joint& joint = chain.joint(i);
    const double* __restrict angle = theta + static_cast<long>(i) * stride;
    if (chain.convention() == Convention::kPlanar) {
      const double length = joint.length;
#pragma omp simd
      for (int s = 0; s < count; ++s) {
        const SinCos t = FastSinCos(angle[s]);
        const double sin_t = t.sin, cos_t = t.cos;
        const double px = x[s], py = y[s] + length;
        x[s] = cos_t * px - sin_t * py;
        y[s] = sin_t * px + cos_t * py;
      }
    } else {
      const double cos_a = std::cos(joint.alpha), sin_a = std::sin(joint.alpha);
      const double a = joint.a, d = joint.d, offset = joint.offset;
#pragma omp simd
      for (int s = 0; s < count; ++s) {
        const SinCos t = FastSinCos(angle[s] + offset);
        const double sin_t = t.sin, cos_t = t.cos;
        const double px = x[s] + a;
        const double py = cos_a * y[s] - sin_a * z[s];
        z[s] = sin_a * y[s] + cos_a * z[s] + d;
        x[s] = cos_t * px - sin_t * py;
        y[s] = sin_t * px + cos_t * py;
      }
    }
  }
}

}  // namespace wsd
