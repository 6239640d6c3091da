#pragma once
// Closed-form eigen decomposition of a symmetric 3x3 matrix (private to segmentation): the
// trigonometric solution of the characteristic cubic for the eigenvalues, cross products of the
// rows of (A - lambda I) for an eigenvector. No iterations, no allocation; double precision.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace landmarker::seg {

/// Eigenvalues of symmetric `a`, ascending.
inline Eigen::Vector3d SymmetricEigenvalues(const Eigen::Matrix3d& a) {
  const double p1 = a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2);
  const double q = a.trace() / 3.0;
  const double d0 = a(0, 0) - q, d1 = a(1, 1) - q, d2 = a(2, 2) - q;
  const double p2 = d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * p1;
  if (p2 <= 0.0) return Eigen::Vector3d::Constant(q);
  const double p = std::sqrt(p2 / 6.0);
  const Eigen::Matrix3d b = (a - q * Eigen::Matrix3d::Identity()) / p;
  const double det = b(0, 0) * (b(1, 1) * b(2, 2) - b(1, 2) * b(2, 1)) -
                     b(0, 1) * (b(1, 0) * b(2, 2) - b(1, 2) * b(2, 0)) +
                     b(0, 2) * (b(1, 0) * b(2, 1) - b(1, 1) * b(2, 0));
  const double r = std::clamp(det / 2.0, -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  const double largest = q + 2.0 * p * std::cos(phi);
  const double smallest = q + 2.0 * p * std::cos(phi + 2.0943951023931957);  // + 2 pi / 3
  const double middle = 3.0 * q - largest - smallest;
  Eigen::Vector3d values(smallest, middle, largest);
  std::sort(values.data(), values.data() + 3);
  return values;
}

/// A unit eigenvector of symmetric `a` for eigenvalue `lambda`. When lambda is a repeated
/// eigenvalue any unit vector of its eigenspace is returned (orthogonal to the dominant row).
inline Eigen::Vector3d SymmetricEigenvector(const Eigen::Matrix3d& a, double lambda) {
  const Eigen::Matrix3d m = a - lambda * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d r0 = m.row(0), r1 = m.row(1), r2 = m.row(2);
  const Eigen::Vector3d c01 = r0.cross(r1), c02 = r0.cross(r2), c12 = r1.cross(r2);
  const double n01 = c01.squaredNorm(), n02 = c02.squaredNorm(), n12 = c12.squaredNorm();
  const double scale = std::max({r0.squaredNorm(), r1.squaredNorm(), r2.squaredNorm()});
  const double best = std::max({n01, n02, n12});
  if (best > 1e-20 * scale * scale && best > 0.0) {
    if (best == n01) return c01 / std::sqrt(n01);
    if (best == n02) return c02 / std::sqrt(n02);
    return c12 / std::sqrt(n12);
  }
  // Rank <= 1: any vector orthogonal to the largest row is an eigenvector.
  Eigen::Vector3d row = r0;
  if (r1.squaredNorm() > row.squaredNorm()) row = r1;
  if (r2.squaredNorm() > row.squaredNorm()) row = r2;
  if (row.squaredNorm() <= 0.0) return Eigen::Vector3d::UnitZ();
  Eigen::Vector3d other = std::abs(row.x()) < 0.9 * row.norm() ? Eigen::Vector3d::UnitX()
                                                              : Eigen::Vector3d::UnitY();
  return row.cross(other).normalized();
}

}  // namespace landmarker::seg
