#include "landmarker/core/cancel.h"
#include "landmarker/sim/sensors.h"
#include "scene_builder.h"
#include "shading.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace landmarker::sim {
namespace {

struct Return {
  float x = 0, y = 0, z = 0, reflectance = 0;
  std::uint32_t label = 0;
  std::uint8_t kind = 0;  // 0 none, 1 return, 2 dropped, 3 outlier
};

// Foliage is a volume, not a skin: a beam that enters a crown or a bush returns from a leaf
// `depth` further in, unless wood (trunk, branches) or anything else stops it first; where the
// depth runs out in a gap between lobes or past the far side, the beam goes on to what lies
// behind. Every shape containing the leaf was entered on the way, so only those are tested.
RayHit EnterFoliage(const SimScene& scene, const Ray& ray, const RayHit& entry, double depth,
                    double max_range) {
  constexpr double kStep = 1e-5;  // [m] past a crossing, so that the next cast finds the next one
  const double t_leaf = entry.t + depth;
  std::array<int, 8> crossed{};
  std::size_t n = 0;
  crossed[n++] = entry.shape;
  double t = entry.t;
  for (int guard = 0; guard < 16; ++guard) {
    const RayHit next = scene.Cast(ray, t + kStep, t_leaf);
    if (!next.hit()) break;
    if (scene.SurfaceOf(next.shape).pattern != Pattern::kLeaves) return next;
    if (n < crossed.size() &&
        std::find(crossed.begin(), crossed.begin() + n, next.shape) == crossed.begin() + n) {
      crossed[n++] = next.shape;
    }
    t = next.t;
  }
  const Eigen::Vector3d leaf = ray.origin + t_leaf * ray.direction;
  for (std::size_t i = 0; i < n; ++i) {
    const int shape = crossed[i];
    if (SignedDistance(scene.shapes[static_cast<std::size_t>(shape)], leaf) < 0) {
      return {t_leaf, shape};
    }
  }
  return scene.Cast(ray, t_leaf, max_range);
}

}  // namespace

const std::array<double, 64>& LidarElevations() {
  static const std::array<double, 64> elevations = [] {
    std::array<double, 64> e{};
    for (int i = 0; i < 32; ++i) e[static_cast<std::size_t>(i)] = (2.0 + (-8.33 - 2.0) * i / 31.0) * M_PI / 180.0;
    for (int i = 0; i < 32; ++i) {
      e[static_cast<std::size_t>(32 + i)] = (-8.83 + (-24.9 + 8.83) * i / 31.0) * M_PI / 180.0;
    }
    return e;
  }();
  return elevations;
}

LidarScan SimulateScan(const SimScene& scene, const DriveTrajectory& trajectory,
                       const Eigen::Isometry3d& imu_from_velo, double t_start, double t_end,
                       const LidarSimOptions& options, std::uint64_t noise_seed) {
  const int steps = options.azimuth_steps;
  const auto& elevations = LidarElevations();
  std::array<double, 64> cos_el{}, sin_el{};
  for (std::size_t b = 0; b < 64; ++b) {
    cos_el[b] = std::cos(elevations[b]);
    sin_el[b] = std::sin(elevations[b]);
  }
  std::vector<Return> returns(static_cast<std::size_t>(steps) * 64);

#pragma omp parallel for schedule(dynamic, 32)
  for (int j = 0; j < steps; ++j) {
    if (CancelRequested()) continue;
    // Firing j happens at sweep fraction f and looks along azimuth pi - 2 pi f: the head turns
    // clockwise seen from above (like KITTI's HDL-64E), from the back via the left side.
    const double f = (j + 0.5) / steps;
    const double t = t_start + f * (t_end - t_start);
    const double azimuth = M_PI - 2.0 * M_PI * f;
    const Eigen::Isometry3d world_from_velo = trajectory.WorldFromImu(t) * imu_from_velo;
    RandomStream rng(noise_seed ^ Mix64(static_cast<std::uint64_t>(j) + 1));
    // A stream of its own, so that the other noise stays as it is whatever the foliage does.
    RandomStream foliage_rng(noise_seed ^
                             Mix64((static_cast<std::uint64_t>(j) + 1) ^ (1ull << 40)));
    const double ca = std::cos(azimuth), sa = std::sin(azimuth);
    for (std::size_t b = 0; b < 64; ++b) {
      Return& out = returns[static_cast<std::size_t>(j) * 64 + b];
      const Eigen::Vector3d dir_velo(cos_el[b] * ca, cos_el[b] * sa, sin_el[b]);
      Ray ray;
      ray.origin = world_from_velo.translation();
      ray.direction = world_from_velo.linear() * dir_velo;
      RayHit hit = scene.Cast(ray, 0.0, options.max_range);
      // Draw every random number for every beam so that one beam's fate never shifts another's.
      const double u_outlier = rng.Uniform(), u_drop = rng.Uniform(), noise = rng.Normal();
      const double refl_noise = rng.Normal(), u_range = rng.Uniform();
      const double u_depth = foliage_rng.Uniform();
      if (hit.hit() && options.foliage_depth > 0 &&
          scene.SurfaceOf(hit.shape).pattern == Pattern::kLeaves) {
        hit = EnterFoliage(scene, ray, hit, -options.foliage_depth * std::log(1.0 - u_depth),
                           options.max_range);
      }
      if (u_outlier < options.outlier_rate) {
        const double limit = hit.hit() ? hit.t : 40.0;
        const double r = options.min_range + u_range * std::max(0.0, limit - options.min_range);
        const Eigen::Vector3d p = dir_velo * r;
        out = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
               static_cast<float>(0.05 * u_range), semantic::kOther, 3};
        continue;
      }
      if (!hit.hit()) continue;
      const Eigen::Vector3d point = ray.origin + hit.t * ray.direction;
      const SurfaceLook look = LookAt(scene, hit.shape, point);
      const double range = hit.t + options.range_noise * noise;
      const double cos_incidence = std::abs(look.normal.dot(ray.direction));
      double p_drop = options.dropout + 0.2 * (hit.t / options.max_range) * (hit.t / options.max_range);
      if (look.reflectance < 0.1f) p_drop += 0.25;
      if (u_drop < p_drop || range < options.min_range || range > options.max_range) {
        out.kind = 2;
        continue;
      }
      const double reflectance = std::clamp(
          look.reflectance * (0.35 + 0.65 * cos_incidence) + options.reflectance_noise * refl_noise, 0.0, 1.0);
      const Eigen::Vector3d p = dir_velo * range;
      const Surface& surface = scene.SurfaceOf(hit.shape);
      out = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
             static_cast<float>(reflectance),
             static_cast<std::uint32_t>(surface.semantic) |
                 (static_cast<std::uint32_t>(surface.landmark) << 16),
             1};
    }
  }
  ThrowIfCancelled();

  LidarScan scan;
  scan.beams = returns.size();
  scan.xyzr.reserve(returns.size() * 4);
  scan.labels.reserve(returns.size());
  for (std::size_t b = 0; b < 64; ++b) {  // ring by ring, top beam first
    for (int j = 0; j < steps; ++j) {
      const Return& r = returns[static_cast<std::size_t>(j) * 64 + b];
      if (r.kind == 2) ++scan.dropped;
      if (r.kind != 1 && r.kind != 3) continue;
      if (r.kind == 3) ++scan.outliers;
      scan.xyzr.insert(scan.xyzr.end(), {r.x, r.y, r.z, r.reflectance});
      scan.labels.push_back(r.label);
      scan.sweep_fraction.push_back(static_cast<float>((j + 0.5) / steps));
    }
  }
  return scan;
}

}  // namespace landmarker::sim
