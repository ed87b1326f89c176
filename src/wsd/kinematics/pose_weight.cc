#include "wsd/kinematics/pose_weight.h"

#include <Eigen/SVD>
#include <cmath>

#include "wsd/core/errors.h"

namespace wsd {
namespace {

void AppendRowMajor(const Eigen::Matrix3d& rotation, std::vector<double>* out) {
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) out->push_back(rotation(row, col));
}

}  // namespace

const std::vector<std::string>& SampleWeightNames() {
  static const std::vector<std::string> names = {"none", "manipulability"};
  return names;
}

const char* SampleWeightName(SampleWeight weight) {
  return weight == SampleWeight::kManipulability ? "manipulability" : "none";
}

SampleWeight ParseSampleWeight(const std::string& name, const std::string& source, const std::string& key) {
  if (name == "none") return SampleWeight::kNone;
  if (name == "manipulability") return SampleWeight::kManipulability;
  throw InputError(source, key, name, "unknown weight (valid: none, manipulability)");
}

int PoseDimension(const Chain& chain) { return chain.planar() ? 3 : 6; }

Eigen::MatrixXd PoseJacobian(const Chain& chain, const Eigen::VectorXd& q) {
  const Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian = chain.Jacobian(q);
  if (!chain.planar()) return jacobian;
  Eigen::MatrixXd pose(3, chain.dof());
  pose << jacobian.row(0), jacobian.row(1), jacobian.row(5);
  return pose;
}

double PoseManipulability(const Chain& chain, const Eigen::VectorXd& q) {
  return Manipulability(PoseJacobian(chain, q));
}

void RequireWeightableChain(const Chain& chain, const std::string& source, const std::string& key) {
  if (chain.dof() < PoseDimension(chain)) {
    throw InputError(source, key, "manipulability",
                     "the manipulability weight needs at least " + std::to_string(PoseDimension(chain)) +
                         " joints (the pose dimension of a " + (chain.planar() ? "planar" : "spatial") + " chain); " +
                         chain.name() + " has " + std::to_string(chain.dof()) +
                         ", so sqrt(det(J J^T)) is 0 everywhere");
  }
}

double ManipulabilityBound(const Chain& chain) {
  double reach = chain.base().translation.norm();
  for (const Joint& joint : chain.joints()) {
    reach += joint.link.translation.norm();
    if (joint.type == JointType::kPrismatic)
      reach += std::max(std::abs(joint.lower + joint.offset), std::abs(joint.upper + joint.offset));
  }
  const int d = PoseDimension(chain);
  return std::pow(chain.dof() * (reach * reach + 1.0) / d, 0.5 * d);
}

int WeightScaleBits(const Chain& chain, long long samples) {
  const double budget = std::ldexp(1.0, 62) / static_cast<double>(samples);
  return std::max(0, static_cast<int>(std::floor(0.5 * std::log2(budget) - std::log2(ManipulabilityBound(chain)))));
}

double RotationGroupVolume(const Chain& chain) { return chain.planar() ? 2.0 * M_PI : 8.0 * M_PI * M_PI; }

double JointBoxVolume(const Chain& chain) {
  double volume = 1.0;
  for (const Joint& joint : chain.joints()) volume *= joint.upper - joint.lower;
  return volume;
}

BatchPoseWeights::BatchPoseWeights(const Chain& chain, int capacity) : capacity_(capacity) {
  for (const Joint& joint : chain.joints()) {
    revolute_.push_back(joint.type == JointType::kRevolute ? 1.0 : 0.0);
    offset_.push_back(joint.offset);
    twist_only_.push_back(joint.link.gamma == 0.0 && joint.link.delta == 0.0 ? 1.0 : 0.0);
    AppendRowMajor(joint.link.Isometry().linear(), &link_rotation_);
    for (int a = 0; a < 3; ++a) link_translation_.push_back(joint.link.translation[a]);
  }
  AppendRowMajor(chain.base().Isometry().linear(), &base_rotation_);
  for (int a = 0; a < 3; ++a) base_translation_.push_back(chain.base().translation[a]);
  for (int a = 0; a < 3; ++a) tool_.push_back(chain.planar() && a == 2 ? 0.0 : chain.tool()[a]);
  view_.joints = chain.dof();
  view_.planar = chain.planar();
  view_.revolute = revolute_.data();
  view_.offset = offset_.data();
  view_.link_rotation = link_rotation_.data();
  view_.twist_only = twist_only_.data();
  view_.link_translation = link_translation_.data();
  view_.base_rotation = base_rotation_.data();
  view_.base_translation = base_translation_.data();
  view_.tool = tool_.data();
  scratch_.resize(PoseWeightScratchSize(chain.dof(), capacity));
}

void BatchPoseWeights::Compute(const double* theta, int stride, int count, double* x, double* y, double* z,
                               double* weight, double* const* rotation) {
  WSD_CHECK(count <= capacity_, "a batch within the capacity");
  PoseWeights(view_, theta, stride, count, scratch_.data(), x, y, z, weight, rotation);
}

}  // namespace wsd
