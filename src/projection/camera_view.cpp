#include "landmarker/projection/camera_view.h"

#include <algorithm>
#include <cmath>

namespace landmarker {
namespace {

struct Distortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  explicit Distortion(const std::vector<double>& d) {
    if (d.size() > 0) k1 = d[0];
    if (d.size() > 1) k2 = d[1];
    if (d.size() > 2) p1 = d[2];
    if (d.size() > 3) p2 = d[3];
    if (d.size() > 4) k3 = d[4];
  }
  bool any() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0 || k3 != 0; }
  // d(r * radial(r)) / dr: the radial map stops being one-to-one where this reaches 0.
  double RadialSlope(double r) const {
    const double r2 = r * r;
    return 1.0 + r2 * (3.0 * k1 + r2 * (5.0 * k2 + r2 * 7.0 * k3));
  }
};

// Largest radius up to which the radial polynomial is increasing (searched up to r = 4).
double MonotonicRadius(const Distortion& d) {
  constexpr double kStep = 1e-3, kLimit = 4.0;
  for (double r = kStep; r <= kLimit; r += kStep) {
    if (d.RadialSlope(r) <= 0.0) return r - kStep;
  }
  return kLimit;
}

}  // namespace

Eigen::Vector2d NormalisedFromPixel(const CameraModel& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Matrix3d& K = camera.K;
  const double yd = (pixel.y() - K(1, 2)) / K(1, 1);
  const double xd = (pixel.x() - K(0, 2) - K(0, 1) * yd) / K(0, 0);
  const Distortion d(camera.distortion);
  if (!d.any()) return {xd, yd};
  double x = xd, y = yd;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
    const double dx = 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x);
    const double dy = d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y;
    if (radial <= 1e-6) break;
    x = (xd - dx) / radial;
    y = (yd - dy) / radial;
  }
  return {x, y};
}

CameraView::CameraView(const CameraModel& camera, const Eigen::Isometry3d& cam_from_map,
                       const ProjectionOptions& options, double margin_px)
    : width_(camera.width), height_(camera.height) {
  R_ = cam_from_map.linear().cast<float>();
  t_ = cam_from_map.translation().cast<float>();
  centre_ = cam_from_map.inverse().translation();
  const Eigen::Matrix3d& K = camera.K;
  fx_ = static_cast<float>(K(0, 0));
  fy_ = static_cast<float>(K(1, 1));
  skew_ = static_cast<float>(K(0, 1));
  cx_ = static_cast<float>(K(0, 2));
  cy_ = static_cast<float>(K(1, 2));
  focal_ = 0.5f * (fx_ + fy_);
  min_depth_ = static_cast<float>(options.min_depth_m);
  max_range_ = options.max_range_m;
  max_range2_ = static_cast<float>(options.max_range_m * options.max_range_m);

  // Normalised bounds of the image border (plus margin), sampled along the border so that
  // distortion is taken into account.
  const double m = margin_px;
  const double u0 = -0.5 - m, u1 = camera.width - 0.5 + m;
  const double v0 = -0.5 - m, v1 = camera.height - 0.5 + m;
  double xlo = 1e9, xhi = -1e9, ylo = 1e9, yhi = -1e9, rmax = 0.0;
  constexpr int kSamples = 64;
  for (int i = 0; i <= kSamples; ++i) {
    const double s = static_cast<double>(i) / kSamples;
    for (const Eigen::Vector2d& pixel :
         {Eigen::Vector2d(u0 + s * (u1 - u0), v0), Eigen::Vector2d(u0 + s * (u1 - u0), v1),
          Eigen::Vector2d(u0, v0 + s * (v1 - v0)), Eigen::Vector2d(u1, v0 + s * (v1 - v0))}) {
      const Eigen::Vector2d n = NormalisedFromPixel(camera, pixel);
      xlo = std::min(xlo, n.x());
      xhi = std::max(xhi, n.x());
      ylo = std::min(ylo, n.y());
      yhi = std::max(yhi, n.y());
      rmax = std::max(rmax, n.norm());
    }
  }
  const Distortion d(camera.distortion);
  distorted_ = d.any();
  if (distorted_) {
    k1_ = static_cast<float>(d.k1);
    k2_ = static_cast<float>(d.k2);
    p1_ = static_cast<float>(d.p1);
    p2_ = static_cast<float>(d.p2);
    k3_ = static_cast<float>(d.k3);
    const double r = std::min(options.distortion_radius_factor * rmax, MonotonicRadius(d));
    max_r2_ = static_cast<float>(r * r);
    // The border samples can bulge (barrel distortion): widen the box to the radius bound.
    const double f = options.distortion_radius_factor;
    xlo = std::max(xlo * f, -r);
    xhi = std::min(xhi * f, r);
    ylo = std::max(ylo * f, -r);
    yhi = std::min(yhi * f, r);
  }
  x_lo_ = static_cast<float>(xlo);
  x_hi_ = static_cast<float>(xhi);
  y_lo_ = static_cast<float>(ylo);
  y_hi_ = static_cast<float>(yhi);

  // Frustum planes in the camera frame (n . c + d >= 0 inside), moved to the map frame:
  // c = R p + t  =>  n_map = R^T n, d_map = n . t + d.
  const std::array<Eigen::Vector4d, 5> in_camera = {
      Eigen::Vector4d(0, 0, 1, -options.min_depth_m),  // z >= near
      Eigen::Vector4d(1, 0, -xlo, 0),                  // x >= xlo z
      Eigen::Vector4d(-1, 0, xhi, 0),                  // x <= xhi z
      Eigen::Vector4d(0, 1, -ylo, 0),                  // y >= ylo z
      Eigen::Vector4d(0, -1, yhi, 0),                  // y <= yhi z
  };
  const Eigen::Matrix3d R = cam_from_map.linear();
  const Eigen::Vector3d t = cam_from_map.translation();
  for (std::size_t i = 0; i < in_camera.size(); ++i) {
    const Eigen::Vector3d n = in_camera[i].head<3>();
    planes_[i].head<3>() = R.transpose() * n;
    planes_[i].w() = n.dot(t) + in_camera[i].w();
  }
}

bool CameraView::BoxMayBeVisible(const Eigen::Vector3f& lo_f, const Eigen::Vector3f& hi_f) const {
  const Eigen::Vector3d lo = lo_f.cast<double>(), hi = hi_f.cast<double>();
  // Range: the box's nearest point to the camera centre.
  const Eigen::Vector3d nearest = centre_.cwiseMax(lo).cwiseMin(hi);
  if ((nearest - centre_).squaredNorm() > max_range_ * max_range_) return false;
  for (const auto& plane : planes_) {
    // The corner furthest along the plane normal decides.
    const Eigen::Vector3d corner(plane.x() >= 0 ? hi.x() : lo.x(), plane.y() >= 0 ? hi.y() : lo.y(),
                                 plane.z() >= 0 ? hi.z() : lo.z());
    if (plane.head<3>().dot(corner) + plane.w() < 0.0) return false;
  }
  return true;
}

}  // namespace landmarker
