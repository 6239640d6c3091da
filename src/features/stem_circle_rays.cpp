#include "landmarker/features/stem_circle.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace landmarker {
namespace {

constexpr int kMaxSteps = 20;
constexpr int kMaxHalvings = 8;
// Rays meeting the circle this close to its tangent (half chord / radius, the cosine of the
// angle of incidence) are fitted by their distance to the circle: a small move of the circle
// changes their range a lot, and a point beyond the tangent has no range to the circle.
constexpr double kGrazingCosine = 0.3;

struct Ray {
  Eigen::Vector2d origin;
  Eigen::Vector2d direction;  // unit
  double range = 0.0;
  bool grazing = false;
};

// Residual of one ray for the circle x = (cx, cy, r), and its gradient.
double Residual(const Ray& ray, const Eigen::Vector3d& x, Eigen::Vector3d& gradient) {
  const Eigen::Vector2d centre = x.head<2>();
  const double radius = x.z();
  const Eigen::Vector2d to_centre = centre - ray.origin;
  const double along = ray.direction.dot(to_centre);
  const double disc = along * along - to_centre.squaredNorm() + radius * radius;
  if (!ray.grazing && along > 0.0 && disc > 0.0) {
    // The ray enters the circle at t = along - s: the residual is measured - predicted range.
    const double s = std::sqrt(disc);
    const Eigen::Vector2d d_centre = (along * ray.direction - to_centre) / s - ray.direction;
    gradient << d_centre, radius / s;
    return ray.range - (along - s);
  }
  const Eigen::Vector2d from_centre = ray.origin + ray.range * ray.direction - centre;
  const double dist = std::max(from_centre.norm(), 1e-12);
  gradient << -from_centre / dist, -1.0;
  return dist - radius;
}

double Cost(const std::vector<Ray>& rays, const Eigen::Vector3d& x) {
  double sum = 0.0;
  Eigen::Vector3d g;
  for (const Ray& ray : rays) {
    const double e = Residual(ray, x, g);
    sum += e * e;
  }
  return sum;
}

// Gauss-Newton with step halving; false when it fails to give a finite positive radius.
bool Solve(const std::vector<Ray>& rays, Eigen::Vector3d& x) {
  double cost = Cost(rays, x);
  for (int step = 0; step < kMaxSteps; ++step) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero(), g;
    for (const Ray& ray : rays) {
      const double e = Residual(ray, x, g);
      jtj += g * g.transpose();
      jtr += g * e;
    }
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(jtj);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return false;
    Eigen::Vector3d delta = ldlt.solve(-jtr);
    if (!delta.allFinite()) return false;
    // The longest of delta, delta / 2, delta / 4, ... that lowers the cost.
    double taken = 0.0;
    for (int h = 0; h < kMaxHalvings; ++h, delta *= 0.5) {
      const Eigen::Vector3d next = x + delta;
      const double next_cost = next.z() > 0.0 ? Cost(rays, next) : cost + 1.0;
      if (next_cost <= cost) {
        x = next;
        cost = next_cost;
        taken = delta.norm();
        break;
      }
    }
    if (taken < 1e-8) break;  // no step lowered the cost, or the last one was negligible
  }
  return x.allFinite() && x.z() > 0.0;
}

double Rms(const std::vector<Ray>& rays, const Eigen::Vector3d& x) {
  return std::sqrt(Cost(rays, x) / static_cast<double>(rays.size()));
}

}  // namespace

StemCircle RefitStemCircleAlongRays(const std::vector<Eigen::Vector2d>& xy,
                                    const std::vector<Eigen::Vector2d>& origins,
                                    const StemCircle& circle, const StemCircleOptions& options) {
  if (!circle.valid || xy.size() != origins.size()) return circle;
  const double radius = 0.5 * circle.diameter;
  const double band = std::max(options.min_band_m, options.band_sigmas * circle.rms);
  std::vector<Ray> rays;
  for (std::size_t i = 0; i < xy.size(); ++i) {
    if (!xy[i].allFinite() || !origins[i].allFinite()) continue;
    if (std::abs((xy[i] - circle.centre).norm() - radius) >= band) continue;
    if ((origins[i] - circle.centre).norm() <= radius + band) continue;  // measured from inside
    const Eigen::Vector2d v = xy[i] - origins[i];
    const double range = v.norm();
    Ray ray{origins[i], v / range, range, false};
    const double off_axis = std::abs(ray.direction.x() * (circle.centre - ray.origin).y() -
                                     ray.direction.y() * (circle.centre - ray.origin).x());
    ray.grazing = off_axis >= radius * std::sqrt(1.0 - kGrazingCosine * kGrazingCosine);
    rays.push_back(ray);
  }
  if (static_cast<int>(rays.size()) < options.min_inliers) return circle;

  Eigen::Vector3d x(circle.centre.x(), circle.centre.y(), radius);
  if (!Solve(rays, x)) return circle;
  // One more round without the rays the refitted circle leaves outside its own band.
  const double refit_band = std::max(options.min_band_m, options.band_sigmas * Rms(rays, x));
  Eigen::Vector3d g;
  std::vector<Ray> kept;
  for (const Ray& ray : rays) {
    if (std::abs(Residual(ray, x, g)) < refit_band) kept.push_back(ray);
  }
  if (static_cast<int>(kept.size()) < options.min_inliers || !Solve(kept, x)) return circle;

  const bool near = (x.head<2>() - circle.centre).norm() < radius && x.z() > 0.5 * radius &&
                    x.z() < 1.5 * radius && 2.0 * x.z() <= options.max_diameter_m;
  if (!near) return circle;
  StemCircle out = circle;
  out.centre = x.head<2>();
  out.diameter = 2.0 * x.z();
  out.rms = Rms(kept, x);
  return out;
}

}  // namespace landmarker
