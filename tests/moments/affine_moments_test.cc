// The affine moment map is exact for any distribution, in particular for an empirical one: mapping
// the sample moments of p must give the sample moments of A p + t computed directly.
#include "wsd/moments/affine_moments.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "wsd/core/rng.h"

namespace wsd {
namespace {

MomentSet EmpiricalMoments(const std::vector<Eigen::Vector3d>& points, int dim, int order) {
  MomentSet m(dim, order);
  m.values().setZero();
  for (const Eigen::Vector3d& p : points)
    for (int i = 0; i < m.size(); ++i) {
      const Exponent& k = m.basis().exponent(i);
      double value = 1.0;
      for (int axis = 0; axis < dim; ++axis) value *= std::pow(p[axis], k[axis]);
      m.values()[i] += value / points.size();
    }
  return m;
}

std::vector<Eigen::Vector3d> SkewedPoints(int count, int dim) {
  Xoshiro256 random(5);
  std::vector<Eigen::Vector3d> points;
  for (int s = 0; s < count; ++s) {
    const double u = random.Normal();
    Eigen::Vector3d p(0.3 + u * u * 0.5, -0.2 + 0.7 * random.Uniform() + 0.2 * u,
                      dim == 3 ? random.Normal() + 0.1 * u * u : 0.0);
    points.push_back(p);
  }
  return points;
}

void ExpectClose(const MomentSet& a, const MomentSet& b, double tolerance) {
  for (int i = 0; i < a.size(); ++i) {
    const double scale = std::max(1.0, std::fabs(b.values()[i]));
    EXPECT_NEAR(a.values()[i], b.values()[i], tolerance * scale) << "index " << i;
  }
}

TEST(AffineMomentsTest, MatchesDirectMomentsOfMappedSamples) {
  for (int dim : {2, 3}) {
    const int order = 6;
    const auto points = SkewedPoints(2000, dim);
    Eigen::MatrixXd A = Eigen::MatrixXd::Random(dim, dim);
    Eigen::VectorXd t = Eigen::VectorXd::Random(dim);
    std::vector<Eigen::Vector3d> mapped;
    for (const Eigen::Vector3d& p : points) {
      Eigen::Vector3d q = Eigen::Vector3d::Zero();
      q.head(dim) = A * p.head(dim) + t;
      mapped.push_back(q);
    }
    ExpectClose(AffineMoments(EmpiricalMoments(points, dim, order), A, t), EmpiricalMoments(mapped, dim, order), 1e-11);
  }
}

TEST(AffineMomentsTest, TranslateAndFixedRotationMatchMappedSamples) {
  const int order = 7;
  const auto points = SkewedPoints(1500, 3);
  const MomentSet p = EmpiricalMoments(points, 3, order);
  const double alpha = 0.83;
  std::vector<Eigen::Vector3d> mapped;
  for (const Eigen::Vector3d& point : points) {
    // Rotation by α in the (y, z) plane, then a shift of x by 0.4.
    mapped.emplace_back(point.x() + 0.4, std::cos(alpha) * point.y() - std::sin(alpha) * point.z(),
                        std::sin(alpha) * point.y() + std::cos(alpha) * point.z());
  }
  MomentSet q = p;
  std::vector<std::complex<double>> phi;
  for (int k = 0; k <= order; ++k) phi.push_back(std::polar(1.0, k * alpha));
  RotateMomentsInPlane(q.basis(), 1, 2, phi, &q.values());
  TranslateMoments(q.basis(), 0, 0.4, &q.values());
  ExpectClose(q, EmpiricalMoments(mapped, 3, order), 1e-12);
}

TEST(AffineMomentsTest, InverseMapRestoresMoments) {
  const auto points = SkewedPoints(500, 3);
  const MomentSet p = EmpiricalMoments(points, 3, 5);
  Eigen::Matrix3d A;
  A << 2.0, 0.3, -0.1, 0.0, 1.5, 0.2, 0.4, 0.0, 0.8;
  const Eigen::Vector3d t(0.1, -0.3, 0.7);
  const MomentSet there = AffineMoments(p, A, t);
  const Eigen::Matrix3d inverse = A.inverse();
  ExpectClose(AffineMoments(there, inverse, -inverse * t), p, 1e-12);
}

}  // namespace
}  // namespace wsd
