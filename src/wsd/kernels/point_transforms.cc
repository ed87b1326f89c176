#include "wsd/kernels/point_transforms.h"

#include "wsd/kernels/fast_math.h"

namespace wsd {

void ApplyRigid(const double* r, const double* t, int count, double* __restrict x, double* __restrict y,
                double* __restrict z) {
  const double r00 = r[0], r01 = r[1], r02 = r[2], r10 = r[3], r11 = r[4], r12 = r[5];
  const double r20 = r[6], r21 = r[7], r22 = r[8], tx = t[0], ty = t[1], tz = t[2];
#pragma omp simd
  for (int s = 0; s < count; ++s) {
    const double px = x[s], py = y[s], pz = z[s];
    x[s] = r00 * px + r01 * py + r02 * pz + tx;
    y[s] = r10 * px + r11 * py + r12 * pz + ty;
    z[s] = r20 * px + r21 * py + r22 * pz + tz;
  }
}

void TwistThenRotate(double cos_beta, double sin_beta, const double* t, double offset, const double* __restrict angle,
                     int count, double* __restrict x, double* __restrict y, double* __restrict z) {
  const double a = t[0], b = t[1], d = t[2];
#pragma omp simd
  for (int s = 0; s < count; ++s) {
    const SinCos c = FastSinCos(angle[s] + offset);
    const double px = x[s] + a;
    const double py = cos_beta * y[s] - sin_beta * z[s] + b;
    z[s] = sin_beta * y[s] + cos_beta * z[s] + d;
    x[s] = c.cos * px - c.sin * py;
    y[s] = c.sin * px + c.cos * py;
  }
}

void ShiftThenRotate(double a, double b, double offset, const double* __restrict angle, int count, double* __restrict x,
                     double* __restrict y) {
#pragma omp simd
  for (int s = 0; s < count; ++s) {
    const SinCos c = FastSinCos(angle[s] + offset);
    const double px = x[s] + a, py = y[s] + b;
    x[s] = c.cos * px - c.sin * py;
    y[s] = c.sin * px + c.cos * py;
  }
}

void Rotate(double offset, const double* __restrict angle, int count, double* __restrict x, double* __restrict y) {
#pragma omp simd
  for (int s = 0; s < count; ++s) {
    const SinCos c = FastSinCos(angle[s] + offset);
    const double px = x[s], py = y[s];
    x[s] = c.cos * px - c.sin * py;
    y[s] = c.sin * px + c.cos * py;
  }
}

void Slide(double offset, const double* __restrict value, int count, double* __restrict z) {
#pragma omp simd
  for (int s = 0; s < count; ++s) z[s] += value[s] + offset;
}

}  // namespace wsd
