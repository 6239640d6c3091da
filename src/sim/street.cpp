#include "landmarker/sim/street.h"

#include <algorithm>
#include <cmath>

namespace landmarker::sim {
namespace {

constexpr double kElevationWavelength = 190.0;  // [m]
constexpr double kTableMargin = 400.0;          // the table covers [-margin, length + margin]

// 5-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGaussNode[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                  0.5384693101056831, 0.9061798459386640};
constexpr double kGaussWeight[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                    0.4786286704993665, 0.2369268850561891};

}  // namespace

StreetGeometry::StreetGeometry(const StreetOptions& options, double bend_phase,
                               double elevation_phase)
    : options_(options), bend_phase_(bend_phase), elevation_phase_(elevation_phase) {
  table_start_ = -kTableMargin;
  const int n = static_cast<int>(std::ceil((options_.length + 2 * kTableMargin) / table_step_)) + 1;
  table_.resize(static_cast<std::size_t>(n));
  // Integrate the unit tangent outwards from s = 0 (the scene origin) in both directions.
  const int zero = static_cast<int>(std::lround(-table_start_ / table_step_));
  auto integrate = [&](double a, double b) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int k = 0; k < 5; ++k) {
      const double th = Heading(mid + half * kGaussNode[k]);
      sum += kGaussWeight[k] * Eigen::Vector2d(std::cos(th), std::sin(th));
    }
    return Eigen::Vector2d(half * sum);
  };
  table_[static_cast<std::size_t>(zero)] = Eigen::Vector2d::Zero();
  for (int i = zero + 1; i < n; ++i) {
    const double s = table_start_ + i * table_step_;
    table_[static_cast<std::size_t>(i)] = table_[static_cast<std::size_t>(i - 1)] + integrate(s - table_step_, s);
  }
  for (int i = zero - 1; i >= 0; --i) {
    const double s = table_start_ + i * table_step_;
    table_[static_cast<std::size_t>(i)] = table_[static_cast<std::size_t>(i + 1)] - integrate(s, s + table_step_);
  }
}

double StreetGeometry::Heading(double s) const {
  const double k = 2.0 * M_PI / options_.curvature_wavelength;
  return options_.heading * M_PI / 180.0 +
         options_.max_curvature / k * (std::sin(k * s + bend_phase_) - std::sin(bend_phase_));
}

double StreetGeometry::Curvature(double s) const {
  const double k = 2.0 * M_PI / options_.curvature_wavelength;
  return options_.max_curvature * std::cos(k * s + bend_phase_);
}

Eigen::Vector2d StreetGeometry::Centre(double s) const {
  const double x = (s - table_start_) / table_step_;
  const int i = std::clamp(static_cast<int>(std::floor(x)), 0, static_cast<int>(table_.size()) - 1);
  const double s0 = table_start_ + i * table_step_;
  if (s == s0) return table_[static_cast<std::size_t>(i)];
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const double half = 0.5 * (s - s0), mid = 0.5 * (s + s0);
  for (int k = 0; k < 5; ++k) {
    const double th = Heading(mid + half * kGaussNode[k]);
    sum += kGaussWeight[k] * Eigen::Vector2d(std::cos(th), std::sin(th));
  }
  return table_[static_cast<std::size_t>(i)] + half * sum;
}

Eigen::Vector2d StreetGeometry::Tangent(double s) const {
  const double th = Heading(s);
  return {std::cos(th), std::sin(th)};
}

Eigen::Vector2d StreetGeometry::Left(double s) const {
  const double th = Heading(s);
  return {-std::sin(th), std::cos(th)};
}

double StreetGeometry::Elevation(double s) const {
  const double k = 2.0 * M_PI / kElevationWavelength;
  return options_.slope * s +
         options_.undulation * (std::sin(k * s + elevation_phase_) - std::sin(elevation_phase_));
}

double StreetGeometry::Gradient(double s) const {
  const double k = 2.0 * M_PI / kElevationWavelength;
  return options_.slope + options_.undulation * k * std::cos(k * s + elevation_phase_);
}

double StreetGeometry::Profile(double d) const {
  const double a = std::abs(d);
  const double w = road_half_width();
  if (a <= w) return -options_.camber * a;
  return -options_.camber * w + options_.kerb_height;
}

Eigen::Vector3d StreetGeometry::Point(double s, double d, double up) const {
  const Eigen::Vector2d xy = Centre(s) + d * Left(s);
  return {xy.x(), xy.y(), Elevation(s) + Profile(d) + up};
}

}  // namespace landmarker::sim
