#include "landmarker/geo/pose.h"

#include <Eigen/SVD>

#include <cmath>

namespace landmarker {

Eigen::Matrix3d RotationFromRollPitchYaw(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d MakeIsometry(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

double OrthonormalityError(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
}

bool IsRotation(const Eigen::Matrix3d& R, double tolerance) {
  if (!R.allFinite()) return false;
  return OrthonormalityError(R) <= tolerance && R.determinant() > 0.0;
}

Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& R) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

Eigen::Isometry3d InterpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                  double fraction) {
  const Eigen::Quaterniond qa(a.linear());
  Eigen::Quaterniond delta = qa.conjugate() * Eigen::Quaterniond(b.linear());
  if (delta.w() < 0.0) delta.coeffs() = -delta.coeffs();  // shortest arc
  const Eigen::AngleAxisd step(delta.normalized());
  // Scaling the angle of the relative rotation is slerp for fractions in [0, 1] and a constant
  // angular velocity beyond (Eigen's slerp is not meant for extrapolation).
  const Eigen::Quaterniond q =
      qa * Eigen::Quaterniond(Eigen::AngleAxisd(fraction * step.angle(), step.axis()));
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = q.normalized().toRotationMatrix();
  out.translation() = a.translation() + fraction * (b.translation() - a.translation());
  return out;
}

double RotationAngle(const Eigen::Isometry3d& pose) {
  return Eigen::AngleAxisd(Eigen::Quaterniond(pose.linear()).normalized()).angle();
}

}  // namespace landmarker
