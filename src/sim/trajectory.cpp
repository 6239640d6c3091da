#include "landmarker/sim/trajectory.h"

#include "landmarker/geo/pose.h"
#include "scene_builder.h"

#include <cmath>

namespace landmarker::sim {
namespace {

constexpr double kSpeedPeriod = 11.0;  // [s] of the slow speed change
constexpr double kSwayPeriod = 6.5;    // [s] of the lane-keeping sway
constexpr double kDiffStep = 1e-3;     // [s] for the finite differences

}  // namespace

DriveTrajectory::DriveTrajectory(const StreetGeometry& street, const DriveOptions& options,
                                 std::uint64_t seed)
    : street_(&street), options_(options) {
  RandomStream r(seed ^ 0x7a9ec7041ULL);
  speed_phase_ = r.Uniform(0.0, 2.0 * M_PI);
  sway_phase_ = r.Uniform(0.0, 2.0 * M_PI);
}

double DriveTrajectory::DistanceAt(double t) const {
  const double w = 2.0 * M_PI / kSpeedPeriod;
  // v(t) = speed + variation * sin(w t + phase), integrated from 0.
  return options_.start + options_.speed * t -
         options_.speed_variation / w * (std::cos(w * t + speed_phase_) - std::cos(speed_phase_));
}

double DriveTrajectory::LateralAt(double t) const {
  const double w = 2.0 * M_PI / kSwayPeriod;
  // No sway when standing still (a parked car does not weave).
  const double amplitude = options_.lateral_sway * std::min(1.0, options_.speed / 2.0);
  return -0.5 * street_->options().lane_width +
         amplitude * (std::sin(w * t + sway_phase_) - std::sin(sway_phase_));
}

Eigen::Isometry3d DriveTrajectory::WorldFromImu(double t) const {
  const StreetGeometry& street = *street_;
  const double s = DistanceAt(t);
  const double d = LateralAt(t);
  const double ds = (DistanceAt(t + kDiffStep) - DistanceAt(t - kDiffStep)) / (2 * kDiffStep);
  const double dd = (LateralAt(t + kDiffStep) - LateralAt(t - kDiffStep)) / (2 * kDiffStep);
  double yaw = street.Heading(s);
  if (ds > 0.2) yaw += std::atan2(dd, ds * (1.0 - street.Curvature(s) * d));
  const double pitch = -std::atan(street.Gradient(s));  // positive = nose down
  const double camber = street.options().camber;
  const double roll = d < 0 ? std::atan(camber) : -std::atan(camber);  // towards the crown
  const Eigen::Matrix3d rotation = RotationFromRollPitchYaw(roll, pitch, yaw);
  const Eigen::Vector3d ground = street.Point(s, d);
  return MakeIsometry(rotation, ground + rotation * Eigen::Vector3d(0, 0, kImuHeight));
}

Eigen::Vector3d DriveTrajectory::Velocity(double t) const {
  return (WorldFromImu(t + kDiffStep).translation() - WorldFromImu(t - kDiffStep).translation()) /
         (2 * kDiffStep);
}

Eigen::Vector3d DriveTrajectory::Acceleration(double t) const {
  return (WorldFromImu(t + kDiffStep).translation() - 2.0 * WorldFromImu(t).translation() +
          WorldFromImu(t - kDiffStep).translation()) /
         (kDiffStep * kDiffStep);
}

Eigen::Vector3d DriveTrajectory::AngularRateBody(double t) const {
  const Eigen::Matrix3d a = WorldFromImu(t - kDiffStep).linear();
  const Eigen::Matrix3d b = WorldFromImu(t + kDiffStep).linear();
  const Eigen::AngleAxisd delta(a.transpose() * b);
  return delta.axis() * delta.angle() / (2 * kDiffStep);
}

}  // namespace landmarker::sim
