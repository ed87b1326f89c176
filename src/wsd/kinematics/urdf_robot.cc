#include "wsd/kinematics/urdf_robot.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "wsd/core/angles.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/xml_guard.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

// The largest URDF file LoadUrdfFile reads (docs/limits.md): the URDFs of the repository are
// about 3 KiB, a humanoid's with every visual, collision and inertial element a few hundred KiB;
// urdfdom takes about 0.7 s and 33 MB for 1 MiB, 6 s and 230 MB for 11 MB.
constexpr size_t kMaxUrdfBytes = 1024 * 1024;

// Keeps urdfdom's console_bridge messages off stderr and remembers the first error, so a parse
// failure becomes one line of ours.
class CaptureErrors : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

// One line: newlines and tabs become spaces.
std::string OneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// The offset of the first byte of `text` that is NUL or does not start a complete UTF-8 sequence,
// or npos. TinyXML 2.6 (under urdfdom) steps over a character by the length its first byte
// announces without looking for the end of the text, so a truncated sequence at the end makes it
// read past the buffer (a fuzz finding, fuzz/regressions/urdf/).
size_t FirstBadByte(const std::string& text) {
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const size_t length = c == 0 ? 0 : c < 0x80 ? 1 : c < 0xC2 ? 0 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : c < 0xF5 ? 4 : 0;
    if (length == 0 || i + length > text.size()) return i;
    for (size_t k = 1; k < length; ++k)
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return i;
    i += length;
  }
  return std::string::npos;
}

urdf::ModelInterfaceSharedPtr Parse(const std::string& text, const std::string& path) {
  const size_t bad = FirstBadByte(text);
  if (bad != std::string::npos) {
    throw InputError(path, "byte " + std::to_string(bad), "",
                     "not a valid URDF: a URDF is UTF-8 text without NUL bytes");
  }
  CheckXmlDepth(text, path);  // before TinyXML, which recurses once per level
  static std::mutex mutex;    // console_bridge's output handler is process-wide
  std::lock_guard<std::mutex> lock(mutex);
  CaptureErrors capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& error) {
    capture.first_error = error.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    const std::string why = capture.first_error.empty() ? "malformed file" : OneLine(capture.first_error);
    // urdfdom's own words (which may name elements of the file), cut short.
    throw InputError(path, "robot", "", "not a valid URDF (urdfdom: " + wsd::OneLine(why, 120) + ")");
  }
  return model;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.translate(Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z));
  transform.rotate(Eigen::Quaterniond(w, x, y, z).normalized());
  return transform;
}

std::string Key(const urdf::Joint& joint, const std::string& element) {
  return "joint[" + joint.name + "]" + (element.empty() ? "" : "." + element);
}

void CheckOrigin(const std::string& path, const urdf::Joint& joint) {
  const urdf::Pose& origin = joint.parent_to_joint_origin_transform;
  double x, y, z, w;
  origin.rotation.getQuaternion(x, y, z, w);
  const double values[7] = {origin.position.x, origin.position.y, origin.position.z, x, y, z, w};
  bool finite = true;
  for (double v : values) finite = finite && std::isfinite(v);
  const double reach = std::max({std::fabs(values[0]), std::fabs(values[1]), std::fabs(values[2])});
  if (!finite || reach > kMaxRobotLength) {
    throw InputError(path, Key(joint, "origin"),
                     "xyz " + ToText(values[0]) + " " + ToText(values[1]) + " " + ToText(values[2]),
                     "an origin must be finite and within ±" + ToText(kMaxRobotLength) + " m");
  }
}

// The rotation taking e_z to the unit axis u.
Eigen::Matrix3d AlignZ(const Eigen::Vector3d& u) {
  if (u == Eigen::Vector3d::UnitZ()) return Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), u).toRotationMatrix();
}

Joint ReadJoint(const std::string& path, const urdf::Joint& source, const UrdfOptions& options) {
  if (source.mimic) {
    throw InputError(path, Key(source, "mimic"), "joint " + source.mimic->joint_name,
                     "mimic joints are not supported (every joint is an independent variable)");
  }
  Joint joint;
  joint.type = source.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
  if (source.type == urdf::Joint::CONTINUOUS) {
    joint.lower = options.continuous_lower;
    joint.upper = options.continuous_upper;
    return joint;
  }
  if (!source.limits)
    throw InputError(path, Key(source, "limit"), "(none)", "a revolute or prismatic joint needs limits");
  const double lower = source.limits->lower, upper = source.limits->upper;
  const std::string value = "lower " + ToText(lower) + " upper " + ToText(upper);
  if (!std::isfinite(lower) || !std::isfinite(upper) || !(upper - lower > kMinJointWidthRadians)) {
    throw InputError(path, Key(source, "limit"), value, "limits must be finite with lower < upper");
  }
  const double bound = joint.type == JointType::kRevolute ? 4.0 * M_PI : kMaxRobotLength;
  if (upper - lower > bound || std::fabs(lower) > kMaxRobotAngleDegrees || std::fabs(upper) > kMaxRobotAngleDegrees) {
    throw InputError(path, Key(source, "limit"), value,
                     joint.type == JointType::kRevolute
                         ? "a revolute range wider than 4π (720°) is not supported"
                         : "a prismatic range wider than " + ToText(kMaxRobotLength) + " m is not supported");
  }
  joint.lower = lower;
  joint.upper = upper;
  return joint;
}

// Folds rotations about z into revolute offsets: T_i = Rz(q + o)·Rz(γ)·L' = Rz(q + o + γ)·L', and a
// link's trailing Rz(δ) commutes into the next revolute joint's rotation. The base's Rz(δ) goes into
// the first joint. Positions and the Jacobian are unchanged.
void FoldZRotations(RigidLink* base, std::vector<Joint>* joints) {
  auto fold_into = [](Joint* joint, double* angle) {
    if (joint->type != JointType::kRevolute || *angle == 0.0) return;
    joint->offset += *angle;
    *angle = 0.0;
  };
  fold_into(&(*joints)[0], &base->delta);
  for (size_t i = 0; i < joints->size(); ++i) {
    Joint& joint = (*joints)[i];
    if (joint.type == JointType::kRevolute && joint.link.gamma != 0.0) {
      joint.link.translation = Eigen::AngleAxisd(-joint.link.gamma, Eigen::Vector3d::UnitZ()) * joint.link.translation;
      joint.offset += joint.link.gamma;
      joint.link.gamma = 0.0;
    }
    if (i + 1 < joints->size()) fold_into(&(*joints)[i + 1], &joint.link.delta);
  }
}

std::string OnlyLeaf(const std::string& path, const urdf::ModelInterface& model) {
  std::vector<urdf::LinkSharedPtr> links;
  model.getLinks(links);
  std::vector<std::string> leaves;
  for (const auto& link : links)
    if (link->child_links.empty()) leaves.push_back(link->name);
  if (leaves.size() == 1) return leaves[0];
  std::string names;
  for (const auto& leaf : leaves) names += (names.empty() ? "" : ", ") + leaf;
  throw InputError(path, "tip", "(none)",
                   "the tree has several leaf links (" + names + "): name the tip link in a robot YAML (tip: LINK)");
}

}  // namespace

Chain LoadUrdfFile(const std::string& path, const UrdfOptions& options) {
  const std::string text =
      ReadFileAtMost(path, kMaxUrdfBytes, "is a folder, not a URDF file", "cannot read the URDF file",
                     "a URDF file may hold at most " + std::to_string(kMaxUrdfBytes / (1024 * 1024)) +
                         " MiB (urdfdom would take seconds and hundreds of MB to parse more)");
  return UrdfFromText(text, path, options);
}

Chain UrdfFromText(const std::string& text, const std::string& path, const UrdfOptions& options) {
  const urdf::ModelInterfaceSharedPtr model = Parse(text, path);
  // urdfdom keeps only the last joint naming a link as its child, which would silently cut a chain.
  std::map<std::string, std::string> parent_joint_of;
  for (const auto& [name, joint] : model->joints_) {
    if (!joint) continue;
    const auto [found, inserted] = parent_joint_of.emplace(joint->child_link_name, name);
    if (!inserted)
      throw InputError(path, "joint[" + name + "].child", joint->child_link_name,
                       "link " + joint->child_link_name + " is already the child of joint " + found->second +
                           "; a link has at most one parent joint");
  }
  if (options.continuous_upper - options.continuous_lower <= kMinJointWidthRadians ||
      options.continuous_upper - options.continuous_lower > 4.0 * M_PI + 1e-12)
    throw InputError(path, "continuous_limits",
                     ToText(options.continuous_lower) + " " + ToText(options.continuous_upper) + " rad",
                     "a continuous joint's range must be wider than " + ToText(kMinJointWidthRadians) +
                         " rad and at most 4π (720°)");
  const std::string base_name = options.base.empty() ? model->getRoot()->name : options.base;
  const std::string tip_name = options.tip.empty() ? OnlyLeaf(path, *model) : options.tip;
  if (!model->getLink(base_name)) throw InputError(path, "base", base_name, "no such link in the URDF");
  urdf::LinkConstSharedPtr link = model->getLink(tip_name);
  if (!link) throw InputError(path, "tip", tip_name, "no such link in the URDF");

  std::vector<urdf::JointConstSharedPtr> path_joints;  // tip to base
  while (link->name != base_name) {
    if (!link->parent_joint) {
      throw InputError(path, "tip", tip_name, "link " + tip_name + " is not below the base link " + base_name);
    }
    path_joints.push_back(link->parent_joint);
    link = link->getParent();
  }
  std::reverse(path_joints.begin(), path_joints.end());

  RigidLink base;
  std::vector<Joint> joints;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transform since the last motion
  for (const urdf::JointConstSharedPtr& source : path_joints) {
    CheckOrigin(path, *source);
    pending = pending * ToIsometry(source->parent_to_joint_origin_transform);
    if (source->type == urdf::Joint::FIXED) continue;
    if (source->type != urdf::Joint::REVOLUTE && source->type != urdf::Joint::CONTINUOUS &&
        source->type != urdf::Joint::PRISMATIC) {
      throw InputError(path, Key(*source, "type"), source->type == urdf::Joint::FLOATING ? "floating" : "planar",
                       "only revolute, continuous, prismatic and fixed joints form a chain");
    }
    const Eigen::Vector3d axis(source->axis.x, source->axis.y, source->axis.z);
    const Eigen::Vector3d unit = axis.normalized();  // all zeros when the norm overflows
    if (!axis.allFinite() || !(axis.norm() >= 1e-9) || !std::isfinite(axis.norm()) || !unit.allFinite() ||
        std::fabs(unit.norm() - 1.0) > 1e-9) {
      throw InputError(path, Key(*source, "axis"), ToText(axis.x()) + " " + ToText(axis.y()) + " " + ToText(axis.z()),
                       "a joint axis must be a finite non-zero vector whose length is finite (|axis| < 1e154)");
    }
    if (static_cast<int>(joints.size()) == kMaxRobotJoints) {
      throw InputError(path, "tip", tip_name, "more than " + ToText(kMaxRobotJoints) + " moving joints to the tip");
    }
    const Eigen::Matrix3d alignment = AlignZ(unit);
    Eigen::Isometry3d aligned = pending;
    aligned.linear() = pending.linear() * alignment;
    if (joints.empty()) {
      base = RigidLink::FromIsometry(aligned);
    } else {
      joints.back().link = RigidLink::FromIsometry(aligned);
    }
    joints.push_back(ReadJoint(path, *source, options));
    pending = Eigen::Isometry3d::Identity();
    pending.linear() = alignment.transpose();
  }
  if (joints.empty()) {
    throw InputError(path, "tip", tip_name, "no moving joint between the base link " + base_name + " and the tip");
  }
  joints.back().link = RigidLink::FromIsometry(pending);
  FoldZRotations(&base, &joints);
  return Chain(options.name.empty() ? model->getName() : options.name, joints, Eigen::Vector3d::Zero(), base);
}

Chain UrdfRobotFromConfig(const ConfigNode& node) {
  node.RequireOnlyKeys({"name", "urdf", "base", "tip", "continuous_limits"});
  const ConfigNode urdf_node = node["urdf"];
  const std::string file = urdf_node.AsString();
  std::filesystem::path resolved = std::filesystem::path(node.source()).parent_path() / file;
  if (std::filesystem::path(file).is_absolute() || !PathExists(resolved.string())) resolved = file;
  if (!IsRegularFile(resolved.string())) urdf_node.Fail("no such URDF file (relative to the robot file's folder)");
  UrdfOptions options;
  options.name = node.Get("name", "");
  options.base = node.Get("base", "");
  options.tip = node.Get("tip", "");
  const ConfigNode range = node["continuous_limits"];
  if (!range.IsNull()) {
    const std::vector<double> limits = range.AsDoubles();
    if (limits.size() != 2 || !std::isfinite(limits[0]) || !std::isfinite(limits[1]) ||
        !((limits[1] - limits[0]) * M_PI / 180.0 > kMinJointWidthRadians) || limits[1] - limits[0] > 720.0 ||
        std::fabs(limits[0]) > kMaxRobotAngleDegrees || std::fabs(limits[1]) > kMaxRobotAngleDegrees) {
      range.Fail("continuous_limits must be [lower, upper] in degrees, lower < upper (wider than " +
                 ToText(kMinJointWidthRadians) + " rad once in radians), at most 720 apart, each within ±" +
                 ToText(kMaxRobotAngleDegrees));
    }
    options.continuous_lower = Radians(limits[0]);
    options.continuous_upper = Radians(limits[1]);
  }
  return LoadUrdfFile(resolved.string(), options);
}

}  // namespace wsd
