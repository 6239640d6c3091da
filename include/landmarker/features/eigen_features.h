#pragma once
// Covariance eigenvalue features of a point set (Weinmann et al. 2015): how line-like, plane-like
// or volumetric an object is, independent of its size. Eigenvalues are sorted l1 >= l2 >= l3 and
// normalised by their sum before the standard formulas are applied.

#include <Eigen/Core>

#include <vector>

namespace landmarker {

struct EigenFeatures {
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();  ///< l1 >= l2 >= l3, normalised to sum 1
  Eigen::Vector3d principal_axis = Eigen::Vector3d::UnitZ();  ///< unit eigenvector of l1
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();          ///< mean of the points [m]
  double linearity = 0.0;           ///< (l1 - l2) / l1
  double planarity = 0.0;           ///< (l2 - l3) / l1
  double scattering = 0.0;          ///< l3 / l1
  double omnivariance = 0.0;        ///< (l1 l2 l3)^(1/3)
  double anisotropy = 0.0;          ///< (l1 - l3) / l1
  double eigenentropy = 0.0;        ///< -sum(l ln l), with 0 ln 0 = 0
  double change_of_curvature = 0.0; ///< l3 / (l1 + l2 + l3)
  /// False when the points have no spread (fewer than 2 distinct points): every feature is 0.
  bool valid = false;
};

/// Eigenvalue features of the (population) covariance of `points`; computed in double precision.
EigenFeatures ComputeEigenFeatures(const std::vector<Eigen::Vector3f>& points);

}  // namespace landmarker
