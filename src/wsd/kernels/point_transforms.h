// The loops of batched forward kinematics (kinematics/batch_fk.h): one rigid motion applied to
// `count` points in structure-of-arrays layout (x[s], y[s], z[s]), vectorised over the points.
// A native kernel (docs/architecture.md, "Build"): plain arrays in and out, no Eigen.
#pragma once

namespace wsd {

// p ← R p + t; r is the rotation row-major (9 values), t the translation (3).
void ApplyRigid(const double* r, const double* t, int count, double* x, double* y, double* z);

// p ← Rz(q_s + offset)(Rx(β) p + t) in one pass (a revolute joint whose link only twists about x
// and translates), with cos β, sin β given and q_s = angle[s].
void TwistThenRotate(double cos_beta, double sin_beta, const double* t, double offset, const double* angle, int count,
                     double* x, double* y, double* z);

// p ← Rz(q_s + offset)(p + (a, b, 0)); z is untouched.
void ShiftThenRotate(double a, double b, double offset, const double* angle, int count, double* x, double* y);

// p ← Rz(q_s + offset) p; z is untouched.
void Rotate(double offset, const double* angle, int count, double* x, double* y);

// z ← z + q_s + offset (a prismatic joint along z).
void Slide(double offset, const double* value, int count, double* z);

}  // namespace wsd
