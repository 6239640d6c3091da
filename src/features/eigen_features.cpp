#include "landmarker/features/eigen_features.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace landmarker {

EigenFeatures ComputeEigenFeatures(const std::vector<Eigen::Vector3f>& points) {
  EigenFeatures f;
  if (points.empty()) return f;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p.cast<double>();
  centroid /= static_cast<double>(points.size());
  f.centroid = centroid;

  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d q = p.cast<double>() - centroid;
    cov += q * q.transpose();
  }
  cov /= static_cast<double>(points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  // The solver sorts ascending; clamp round-off negatives to zero.
  Eigen::Vector3d l(std::max(solver.eigenvalues()[2], 0.0), std::max(solver.eigenvalues()[1], 0.0),
                    std::max(solver.eigenvalues()[0], 0.0));
  const double sum = l.sum();
  if (!(sum > 0.0) || !std::isfinite(sum)) return f;
  l /= sum;
  f.valid = true;
  f.eigenvalues = l;
  f.principal_axis = solver.eigenvectors().col(2).normalized();
  f.linearity = (l[0] - l[1]) / l[0];
  f.planarity = (l[1] - l[2]) / l[0];
  f.scattering = l[2] / l[0];
  f.omnivariance = std::cbrt(l[0] * l[1] * l[2]);
  f.anisotropy = (l[0] - l[2]) / l[0];
  for (int i = 0; i < 3; ++i) {
    if (l[i] > 0.0) f.eigenentropy -= l[i] * std::log(l[i]);
  }
  f.change_of_curvature = l[2];  // l3 / (l1 + l2 + l3) with the sum normalised to 1
  return f;
}

}  // namespace landmarker
