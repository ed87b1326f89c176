// A program outside wsd's tree, built against an installed wsd (find_package(wsd), wsd::moments).
// It checks the exact moments of planar-2 (two links of 0.5 m, θ ~ U[−π, π]) against closed forms:
// |p|² = 0.5 + 0.5 cos θ₂, so E[|p|²] = 0.5 and E[|p|⁴] = 0.25 + 0.25 E[cos² θ₂] = 0.375.
#include <cmath>
#include <cstdio>

#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"

int main() {
  const wsd::Chain chain = wsd::ResolveRobot("planar-2");
  const wsd::MomentSet m = wsd::MomentBackend::Create("exact")->Compute(chain, 4).moments;
  const double second = m(2, 0) + m(0, 2);
  const double fourth = m(4, 0) + 2.0 * m(2, 2) + m(0, 4);
  std::printf("E[|p|^2] = %.17g (0.5), E[|p|^4] = %.17g (0.375)\n", second, fourth);
  return std::fabs(second - 0.5) < 1e-14 && std::fabs(fourth - 0.375) < 1e-14 ? 0 : 1;
}
