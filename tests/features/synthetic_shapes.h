#pragma once
// Seeded synthetic object clouds (z up) for feature and classifier tests.

#include "landmarker/core/point_cloud.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace landmarker::test {

inline PointCloud FromPoints(std::vector<Eigen::Vector3f> points) {
  PointCloud cloud;
  cloud.points = std::move(points);
  return cloud;
}

/// Surface of a vertical cylinder standing on z = 0.
inline PointCloud Cylinder(double radius, double height, int n, std::uint64_t seed,
                           double noise = 0.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * u(rng), r = radius + noise * g(rng);
    p.emplace_back(r * std::cos(a), r * std::sin(a), height * u(rng));
  }
  return FromPoints(std::move(p));
}

/// Surface of a sphere centred at `centre`.
inline PointCloud Sphere(double radius, int n, std::uint64_t seed,
                         Eigen::Vector3d centre = Eigen::Vector3d::Zero(), double noise = 0.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    if (d.norm() < 1e-9) d = Eigen::Vector3d::UnitX();
    p.push_back((centre + d.normalized() * (radius + noise * g(rng))).cast<float>());
  }
  return FromPoints(std::move(p));
}

/// A vertical rectangle (wall-like plane) of the given width and height in the xz plane.
inline PointCloud Plane(double width, double height, int n, std::uint64_t seed,
                        double noise = 0.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < n; ++i) p.emplace_back(width * u(rng), noise * g(rng), height * u(rng));
  return FromPoints(std::move(p));
}

/// A solid axis-aligned box with points on its surface.
inline PointCloud BoxSurface(Eigen::Vector3d size, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> face(0, 5);
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d q(u(rng) * size.x(), u(rng) * size.y(), u(rng) * size.z());
    const int f = face(rng);
    q[f / 2] = (f % 2) ? size[f / 2] : 0.0;
    p.push_back(q.cast<float>());
  }
  return FromPoints(std::move(p));
}

/// A tree: a thin trunk cylinder and a spherical crown above it.
inline PointCloud Tree(double trunk_height, double crown_radius, int n, std::uint64_t seed) {
  PointCloud trunk = Cylinder(0.15, trunk_height, n / 4, seed);
  PointCloud crown = Sphere(crown_radius, n - n / 4, seed + 1,
                            Eigen::Vector3d(0, 0, trunk_height + crown_radius * 0.8), 0.1);
  trunk.points.insert(trunk.points.end(), crown.points.begin(), crown.points.end());
  return trunk;
}

inline PointCloud Transformed(const PointCloud& cloud, const Eigen::Isometry3d& to_from_cloud) {
  PointCloud out = cloud;
  for (auto& p : out.points) p = (to_from_cloud * p.cast<double>()).cast<float>();
  return out;
}

}  // namespace landmarker::test
