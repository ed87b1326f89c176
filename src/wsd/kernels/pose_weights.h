// The loop of the manipulability weight (kinematics/pose_weight.h): for a batch of joint vectors,
// the end-effector point and w(q) = √det(J Jᵀ) of the pose Jacobian J (docs/mathematics.md,
// "Reachability without inverse kinematics"), vectorised over the configurations.
//
// det(J Jᵀ) does not change when the velocity's reference point moves (the map v ↦ v + ω × r is
// unimodular) or when every column is rotated by one rotation, so the kernel uses the base frame
// and the base origin as reference: column i is the joint axis in Plücker coordinates,
//     revolute   [o_i × z_i; z_i],     prismatic   [z_i; 0],
// with z_i, o_i the axis and origin of the frame before joint i's motion (planar chains: the rows
// v_x, v_y, ω_z). w does not depend on q_1 (its motion moves every later column by one rigid
// motion of the first axis), so the kernel expresses the columns in the frame after joint 1's
// motion, where column 1 is constant, and walks joints 2 … n carrying that frame,
// F ← F · M_i(q_i) · L_i (a link that only twists about x, as DH links do, takes 12 products, not 27);
// it accumulates the Gram matrix G = Σ_i c_i c_iᵀ and takes det G from its LDLᵀ factorisation (a
// pivot <= 0, which only round-off at a singularity gives, makes w = 0). The tool point and frame
// are mapped to the base frame at the end, through B · M_1(q_1).
// A native kernel (docs/architecture.md, "Build"): plain arrays in and out, no Eigen.
#pragma once

namespace wsd {

// A chain as the kernel reads it (every array owned by the caller).
struct FrameChainView {
  int joints = 0;
  bool planar = false;                       // task rows v_x, v_y, ω_z (else the 6 rows v, ω)
  const double* revolute = nullptr;          // per joint: 1 revolute, 0 prismatic
  const double* offset = nullptr;            // per joint: added to q_i
  const double* link_rotation = nullptr;     // per joint: 9 values, row-major
  const double* twist_only = nullptr;        // per joint: 1 when the link rotation is Rx(β) (only columns 1, 2 mix)
  const double* link_translation = nullptr;  // per joint: 3 values
  const double* base_rotation = nullptr;     // 9 values, row-major
  const double* base_translation = nullptr;  // 3 values
  const double* tool = nullptr;              // 3 values, the tool point in the last frame
};

// The rows of the pose Jacobian: 3 (planar) or 6.
inline int PoseRows(const FrameChainView& chain) { return chain.planar ? 3 : 6; }

// angle: joint-major, q_i of configuration s at angle[i * stride + s], s < count <= stride.
// Writes x, y, z (z = 0 for planar chains) and weight for every s < count; rotation, when not
// null, receives the 9 row-major entries of the tool frame's rotation, rotation[e][s].
// scratch: PoseWeightScratchSize(chain.joints, count) doubles.
void PoseWeights(const FrameChainView& chain, const double* angle, int stride, int count, double* scratch, double* x,
                 double* y, double* z, double* weight, double* const* rotation);
long PoseWeightScratchSize(int joints, int count);

}  // namespace wsd
