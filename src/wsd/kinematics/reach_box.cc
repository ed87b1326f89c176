#include "wsd/kinematics/reach_box.h"

#include <algorithm>
#include <cmath>

namespace wsd {
namespace {

struct Enclosure {
  Eigen::Vector3d lower, upper;
  double radius;  // max ‖p‖
};

void Clip(Enclosure* e) {
  for (int a = 0; a < 3; ++a) {
    e->lower[a] = std::max(e->lower[a], -e->radius);
    e->upper[a] = std::min(e->upper[a], e->radius);
  }
  double corner = 0.0;
  for (int a = 0; a < 3; ++a) corner += std::pow(std::max(std::abs(e->lower[a]), std::abs(e->upper[a])), 2);
  e->radius = std::min(e->radius, std::sqrt(corner));
}

void ApplyRigid(const RigidLink& link, Enclosure* e) {
  const Eigen::Isometry3d transform = link.Isometry();
  const Eigen::Vector3d centre = 0.5 * (e->lower + e->upper), half = 0.5 * (e->upper - e->lower);
  const Eigen::Vector3d moved = transform * centre;
  const Eigen::Vector3d width = transform.linear().cwiseAbs() * half;
  e->lower = moved - width;
  e->upper = moved + width;
  e->radius += link.translation.norm();
  Clip(e);
}

// max of cos(φ) over φ ∈ [lo, hi] (hi − lo < 2π).
double MaxCos(double lo, double hi) {
  const double turns = std::ceil(lo / (2.0 * M_PI));
  if (turns * 2.0 * M_PI <= hi) return 1.0;
  return std::max(std::cos(lo), std::cos(hi));
}

void ApplyRotation(double lo, double hi, Enclosure* e) {
  if (hi - lo >= 2.0 * M_PI) {
    double rho = 0.0;
    for (double x : {e->lower[0], e->upper[0]}) {
      for (double y : {e->lower[1], e->upper[1]}) rho = std::max(rho, std::hypot(x, y));
    }
    rho = std::min(rho, e->radius);
    e->lower.head<2>().setConstant(-rho);
    e->upper.head<2>().setConstant(rho);
    return;
  }
  double x_max = -INFINITY, x_min = INFINITY, y_max = -INFINITY, y_min = INFINITY;
  for (double x : {e->lower[0], e->upper[0]}) {
    for (double y : {e->lower[1], e->upper[1]}) {
      const double rho = std::hypot(x, y), phi = std::atan2(y, x);
      // x' = ρ cos(θ + φ), y' = ρ sin(θ + φ) = ρ cos(θ + φ − π/2); min cos = −max cos(· + π).
      x_max = std::max(x_max, rho * MaxCos(lo + phi, hi + phi));
      x_min = std::min(x_min, -rho * MaxCos(lo + phi + M_PI, hi + phi + M_PI));
      y_max = std::max(y_max, rho * MaxCos(lo + phi - M_PI / 2, hi + phi - M_PI / 2));
      y_min = std::min(y_min, -rho * MaxCos(lo + phi + M_PI / 2, hi + phi + M_PI / 2));
    }
  }
  e->lower[0] = x_min, e->upper[0] = x_max, e->lower[1] = y_min, e->upper[1] = y_max;
  Clip(e);
}

}  // namespace

ReachBox ChainReachBox(const Chain& chain) {
  Enclosure e{chain.tool(), chain.tool(), chain.tool().norm()};
  for (int i = chain.dof() - 1; i >= 0; --i) {
    const Joint& joint = chain.joint(i);
    ApplyRigid(joint.link, &e);
    const double lo = joint.lower + joint.offset, hi = joint.upper + joint.offset;
    if (joint.type == JointType::kRevolute) {
      ApplyRotation(lo, hi, &e);
    } else {
      e.lower[2] += lo;
      e.upper[2] += hi;
      e.radius += std::max(std::abs(lo), std::abs(hi));
      Clip(&e);
    }
  }
  ApplyRigid(chain.base(), &e);
  const int dim = chain.task_dim();
  ReachBox box{e.lower.head(dim), e.upper.head(dim)};
  const Eigen::VectorXd margin = 1e-9 * (box.upper - box.lower).cwiseMax(1e-9);
  box.lower -= margin;
  box.upper += margin;
  return box;
}

}  // namespace wsd
