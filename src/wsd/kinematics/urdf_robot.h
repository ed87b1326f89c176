// Robots from URDF (urdfdom), mapped onto Chain (docs/robots.md, "URDF").
//
// The chain runs from the `base` link to the `tip` link. URDF joint j has an origin O_j (parent
// link → joint frame, xyz then rpy) and moves about or along its unit axis u_j. With A_j a rotation
// taking e_z to u_j, Rot(u_j, θ) = A_j Rz(θ) A_jᵀ, so
//     B · O_1 M(q_1) O_2 M(q_2) ⋯ = (O_1 A_1) Rz(q_1) (A_1ᵀ O_2 A_2) Rz(q_2) ⋯ (A_nᵀ F):
// the base transform is O_1 A_1, joint i's link is A_iᵀ O_{i+1} A_{i+1}, the last link is A_nᵀ F
// (F the fixed joints from the last moving joint to the tip), and the tool point is the tip
// link's origin. Fixed joints are folded into the next transform. Rotations about z next to a
// revolute joint are folded into its offset, so DH-like URDFs give DH-like links.
//   revolute:   limits from <limit lower upper> (radians)
//   continuous: the range given by the caller (default ±180°)
//   prismatic:  limits from <limit> (metres)
// A mimic joint, a floating or planar joint, a zero axis, empty or non-finite limits, a tip that is
// not below the base, more than kMaxRobotJoints moving joints, or a malformed file is an
// InputError naming the file, the element and the value.
#pragma once

#include <string>

#include "wsd/kinematics/chain.h"

namespace wsd {

class ConfigNode;

struct UrdfOptions {
  std::string base;  // "" = the root link
  std::string tip;   // "" = the only leaf link (an error when the tree branches)
  double continuous_lower = -M_PI, continuous_upper = M_PI;  // [rad]
  std::string name;                                          // "" = the URDF's robot name
};

// Reads `path` (a URDF file).
Chain LoadUrdfFile(const std::string& path, const UrdfOptions& options = UrdfOptions());
// The URDF `text`, as if read from `path` (named in errors).
Chain UrdfFromText(const std::string& text, const std::string& path, const UrdfOptions& options = UrdfOptions());

// A robot YAML naming a URDF (the path relative to the YAML's folder, then the working directory):
//   name: panda              # optional
//   urdf: panda.urdf
//   base: panda_link0        # optional, default the root link
//   tip: panda_link8         # optional, default the only leaf
//   continuous_limits: [-180, 180]   # optional, degrees
Chain UrdfRobotFromConfig(const ConfigNode& node);

}  // namespace wsd
