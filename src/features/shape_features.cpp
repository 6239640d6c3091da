#include "landmarker/features/shape_features.h"

#include "landmarker/features/eigen_features.h"
#include "landmarker/features/stem_circle.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace landmarker {
namespace {

// Running horizontal moments of a band of points.
struct Band {
  double n = 0.0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double sum_sq = 0.0;  // sum of |xy|^2

  void Add(const Eigen::Vector2d& xy) {
    n += 1.0;
    sum += xy;
    sum_sq += xy.squaredNorm();
  }
  Eigen::Vector2d Mean() const { return n > 0 ? Eigen::Vector2d(sum / n) : Eigen::Vector2d::Zero(); }
  // 2 x RMS distance to the band's own centroid.
  double Width() const {
    if (n <= 0) return 0.0;
    const double variance = sum_sq / n - Mean().squaredNorm();
    return 2.0 * std::sqrt(std::max(variance, 0.0));
  }
};

}  // namespace

ShapeFeatures ComputeShapeFeatures(const std::vector<Eigen::Vector3f>& points) {
  ShapeFeatures f;
  if (points.empty()) return f;
  const double n = static_cast<double>(points.size());
  f.log_points = std::log10(n);

  // Coordinates relative to the first point keep the moments well conditioned in double.
  const Eigen::Vector3d ref = points.front().cast<double>();
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  Eigen::Vector2d xy_mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d q = p.cast<double>() - ref;
    z_min = std::min(z_min, q.z());
    z_max = std::max(z_max, q.z());
    xy_mean += q.head<2>();
  }
  xy_mean /= n;
  f.height = z_max - z_min;

  // Horizontal principal axes for the extents.
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d d = (p.cast<double>() - ref).head<2>() - xy_mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(cov);
  const Eigen::Vector2d major = solver.eigenvectors().col(1);
  const Eigen::Vector2d minor(-major.y(), major.x());
  double lo_major = std::numeric_limits<double>::infinity(), hi_major = -lo_major;
  double lo_minor = lo_major, hi_minor = hi_major;
  for (const auto& p : points) {
    const Eigen::Vector2d d = (p.cast<double>() - ref).head<2>();
    lo_major = std::min(lo_major, d.dot(major));
    hi_major = std::max(hi_major, d.dot(major));
    lo_minor = std::min(lo_minor, d.dot(minor));
    hi_minor = std::max(hi_minor, d.dot(minor));
  }
  f.extent_major = hi_major - lo_major;
  f.extent_minor = hi_minor - lo_minor;

  const EigenFeatures eigen = ComputeEigenFeatures(points);
  if (eigen.valid) {
    const double c = std::clamp(std::abs(eigen.principal_axis.z()), 0.0, 1.0);
    f.verticality = std::acos(c) * 180.0 / M_PI;
  }

  // Vertical profile: equal-height slices, and two bands anchored at the lowest point.
  std::array<Band, kProfileSlices> slices;
  Band band_0_1, band_1_2;
  for (const auto& p : points) {
    const Eigen::Vector3d q = p.cast<double>() - ref;
    const Eigen::Vector2d xy = q.head<2>();
    const double above = q.z() - z_min;
    int s = f.height > 0.0 ? static_cast<int>(above / f.height * kProfileSlices) : 0;
    s = std::clamp(s, 0, kProfileSlices - 1);
    slices[static_cast<std::size_t>(s)].Add(xy);
    if (above < 1.0) {
      band_0_1.Add(xy);
    } else if (above < 2.0) {
      band_1_2.Add(xy);
    }
  }
  for (int s = 0; s < kProfileSlices; ++s) {
    const Band& b = slices[static_cast<std::size_t>(s)];
    f.slice_width[static_cast<std::size_t>(s)] = b.Width();
    f.slice_fraction[static_cast<std::size_t>(s)] = b.n / n;
    if (b.n > 0) f.axis_wander = std::max(f.axis_wander, (b.Mean() - xy_mean).norm());
  }
  f.width_0_1m = band_0_1.Width();
  f.width_1_2m = band_1_2.Width();
  const StemCircle stem = FitStemAtBreastHeight(points);
  if (stem.valid) {
    f.stem_diameter = stem.diameter;
    f.stem_arc_deg = stem.arc_deg;
  }
  return f;
}

}  // namespace landmarker
