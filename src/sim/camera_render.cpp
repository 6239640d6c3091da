#include "landmarker/core/cancel.h"
#include "landmarker/sim/sensors.h"
#include "shading.h"

#include <Eigen/LU>

#include <cmath>

namespace landmarker::sim {
namespace {

constexpr double kNear = 0.05;    // [m]
constexpr double kFar = 2000.0;   // [m]

}  // namespace

Ray PixelRay(const Eigen::Matrix<double, 3, 4>& projection, double u, double v) {
  // P = [M | p4]: the centre solves M C + p4 = 0, a pixel's direction is M^-1 (u, v, 1).
  const Eigen::Matrix3d m = projection.leftCols<3>();
  const Eigen::Matrix3d m_inv = m.inverse();
  Ray ray;
  ray.origin = -m_inv * projection.col(3);
  ray.direction = (m_inv * Eigen::Vector3d(u, v, 1.0)).normalized();
  return ray;
}

CameraView RenderCamera(const SimScene& scene, const Eigen::Isometry3d& world_from_rect,
                        const Eigen::Matrix<double, 3, 4>& projection, int width, int height) {
  CameraView view;
  view.width = width;
  view.height = height;
  const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  view.rgb.assign(3 * pixels, 0);
  view.instance.assign(pixels, 0);
  view.amodal.assign(pixels, 0);
  view.depth.assign(pixels, std::numeric_limits<float>::infinity());
  const Eigen::Matrix3d m_inv = projection.leftCols<3>().inverse();
  const Eigen::Vector3d origin = world_from_rect * (-m_inv * projection.col(3));
  const Eigen::Matrix3d rotate = world_from_rect.linear() * m_inv;

#pragma omp parallel for schedule(dynamic, 4)
  for (int row = 0; row < height; ++row) {
    if (CancelRequested()) continue;
    for (int col = 0; col < width; ++col) {
      Ray ray;
      ray.origin = origin;
      ray.direction = (rotate * Eigen::Vector3d(col, row, 1.0)).normalized();
      const RayHit hit = scene.Cast(ray, kNear, kFar);
      const std::size_t index = static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                                static_cast<std::size_t>(col);
      Eigen::Vector3f colour;
      if (hit.hit()) {
        const Eigen::Vector3d point = ray.origin + hit.t * ray.direction;
        const SurfaceLook look = LookAt(scene, hit.shape, point);
        colour = ShadeHit(scene, look, ray.direction, hit.t);
        view.instance[index] = static_cast<std::uint16_t>(scene.SurfaceOf(hit.shape).landmark);
        view.depth[index] = static_cast<float>(hit.t);
        if (view.instance[index] != 0) {
          view.amodal[index] = view.instance[index];
        } else {
          const RayHit behind = scene.CastLandmarks(ray, hit.t, kFar);
          if (behind.hit()) {
            view.amodal[index] = static_cast<std::uint16_t>(scene.SurfaceOf(behind.shape).landmark);
          }
        }
      } else {
        colour = SkyColour(ray.direction);
      }
      for (int c = 0; c < 3; ++c) view.rgb[3 * index + static_cast<std::size_t>(c)] = ToSrgb8(colour[c]);
    }
  }
  ThrowIfCancelled();
  return view;
}

}  // namespace landmarker::sim
