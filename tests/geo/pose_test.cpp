#include "landmarker/geo/pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace landmarker {
namespace {

Eigen::Matrix3d Rx(double a) {
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return R;
}
Eigen::Matrix3d Ry(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return R;
}
Eigen::Matrix3d Rz(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}

TEST(Pose, RollPitchYawIsRzRyRx) {
  const double roll = 0.1, pitch = -0.2, yaw = 2.5;
  const Eigen::Matrix3d expected = Rz(yaw) * Ry(pitch) * Rx(roll);
  EXPECT_LT((RotationFromRollPitchYaw(roll, pitch, yaw) - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Pose, InterpolationIsLinearInTranslationAndSlerpInRotation) {
  const Eigen::Isometry3d a = MakeIsometry(Eigen::Matrix3d::Identity(), {0, 0, 0});
  const Eigen::Isometry3d b = MakeIsometry(Rz(M_PI / 2), {2, -4, 1});
  const Eigen::Isometry3d q = InterpolatePose(a, b, 0.25);
  EXPECT_LT((q.translation() - Eigen::Vector3d(0.5, -1.0, 0.25)).norm(), 1e-12);
  EXPECT_LT((q.linear() - Rz(M_PI / 8)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(InterpolatePose(a, b, 0.0).isApprox(a, 1e-12));
  EXPECT_TRUE(InterpolatePose(a, b, 1.0).isApprox(b, 1e-12));
}

TEST(Pose, SlerpTakesTheShortArc) {
  // 170 deg to -170 deg: the short way crosses 180 deg, not 0.
  const Eigen::Isometry3d a = MakeIsometry(Rz(170.0 * M_PI / 180.0), Eigen::Vector3d::Zero());
  const Eigen::Isometry3d b = MakeIsometry(Rz(-170.0 * M_PI / 180.0), Eigen::Vector3d::Zero());
  EXPECT_LT((InterpolatePose(a, b, 0.5).linear() - Rz(M_PI)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Pose, MatchesEigenSlerpOnRandomRotations) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond qa = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Eigen::Quaterniond qb = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const double f = 0.5 * (u(rng) + 1.0);
    const Eigen::Isometry3d a = MakeIsometry(qa.toRotationMatrix(), Eigen::Vector3d::Zero());
    const Eigen::Isometry3d b = MakeIsometry(qb.toRotationMatrix(), Eigen::Vector3d::Zero());
    const Eigen::Matrix3d expected = qa.slerp(f, qb).toRotationMatrix();
    EXPECT_LT((InterpolatePose(a, b, f).linear() - expected).cwiseAbs().maxCoeff(), 1e-9) << i;
  }
}

TEST(Pose, ExtrapolatesAtConstantVelocity) {
  const Eigen::Isometry3d a = MakeIsometry(Rz(0.0), {0, 0, 0});
  const Eigen::Isometry3d b = MakeIsometry(Rz(0.1), {1, 0, 0});
  const Eigen::Isometry3d c = InterpolatePose(a, b, 1.5);
  EXPECT_LT((c.translation() - Eigen::Vector3d(1.5, 0, 0)).norm(), 1e-12);
  EXPECT_LT((c.linear() - Rz(0.15)).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::Isometry3d d = InterpolatePose(a, b, -0.5);
  EXPECT_LT((d.linear() - Rz(-0.05)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Pose, RotationChecks) {
  EXPECT_TRUE(IsRotation(Rz(0.3) * Rx(1.0)));
  Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity();
  reflection(2, 2) = -1;
  EXPECT_FALSE(IsRotation(reflection));
  Eigen::Matrix3d sloppy = Rz(0.3);
  sloppy(0, 0) += 0.01;
  EXPECT_FALSE(IsRotation(sloppy));
  EXPECT_GT(OrthonormalityError(sloppy), 0.005);
  // Rounded to 7 digits like KITTI's files: accepted and snapped back.
  Eigen::Matrix3d rounded = (Rz(0.3) * 1e7).array().round().matrix() / 1e7;
  EXPECT_TRUE(IsRotation(rounded));
  EXPECT_LT(OrthonormalityError(NearestRotation(rounded)), 1e-12);
  EXPECT_LT((NearestRotation(rounded) - Rz(0.3)).cwiseAbs().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace landmarker
