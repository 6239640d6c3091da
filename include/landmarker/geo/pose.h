#pragma once
// Small rigid-motion helpers shared by the readers and the map builder: the INS rotation
// convention, rotation checks for calibration files, and pose interpolation (linear translation,
// slerp rotation) that also extrapolates at constant velocity when asked to.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace landmarker {

/// Rz(yaw) * Ry(pitch) * Rx(roll) [rad]: the OXTS/INS convention (yaw 0 = east, counter-clockwise).
Eigen::Matrix3d RotationFromRollPitchYaw(double roll, double pitch, double yaw);

/// The isometry with rotation `R` and translation `t`.
Eigen::Isometry3d MakeIsometry(const Eigen::Matrix3d& R, const Eigen::Vector3d& t);

/// max |R^T R - I| (0 for a perfect rotation).
double OrthonormalityError(const Eigen::Matrix3d& R);
/// True if R is orthonormal within `tolerance` and has determinant +1 (not a reflection).
bool IsRotation(const Eigen::Matrix3d& R, double tolerance = 1e-3);
/// The rotation closest to R in the Frobenius norm (SVD); removes rounding of printed matrices.
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& R);

/// The pose `fraction` of the way from `a` to `b`: translation linear, rotation along the
/// shortest arc (slerp). Fractions outside [0, 1] extrapolate with the same constant velocity.
Eigen::Isometry3d InterpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                  double fraction);

/// Rotation angle of `pose` [rad] and translation length [m], for comparing poses in tests/logs.
double RotationAngle(const Eigen::Isometry3d& pose);

}  // namespace landmarker
