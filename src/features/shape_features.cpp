#include "landmarker/features/shape_features.h"

#include "landmarker/features/eigen_features.h"
#include "landmarker/features/stem_circle.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace landmarker {
namespace {

// The median (the mean of the middle two for an even count), so that flipping an axis flips
// the result with it.
double Median(std::vector<double>& values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(values.begin(), mid));
}

// The horizontal positions of a band of points, in the object's horizontal principal frame.
struct Band {
  std::vector<Eigen::Vector2d> xy;

  double Count() const { return static_cast<double>(xy.size()); }

  Eigen::Vector2d Centre(ProfileWidth width) const {
    if (xy.empty()) return Eigen::Vector2d::Zero();
    if (width == ProfileWidth::kRms) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (const auto& p : xy) sum += p;
      return sum / Count();
    }
    std::vector<double> u, v;
    u.reserve(xy.size());
    v.reserve(xy.size());
    for (const auto& p : xy) {
      u.push_back(p.x());
      v.push_back(p.y());
    }
    return {Median(u), Median(v)};
  }

  double Width(ProfileWidth width) const { return Width(width, Centre(width)); }

  // The width about `centre`, which must be Centre(width) (passed in where the caller needs it
  // too: in median mode it takes a sort per coordinate).
  double Width(ProfileWidth width, const Eigen::Vector2d& centre) const {
    if (xy.empty()) return 0.0;
    if (width == ProfileWidth::kRms) {
      double sum_sq = 0.0;
      for (const auto& p : xy) sum_sq += (p - centre).squaredNorm();
      return 2.0 * std::sqrt(sum_sq / Count());
    }
    std::vector<double> distance;
    distance.reserve(xy.size());
    for (const auto& p : xy) distance.push_back((p - centre).norm());
    return 2.0 * Median(distance);
  }
};

}  // namespace

ShapeFeatures ComputeShapeFeatures(const std::vector<Eigen::Vector3f>& points,
                                   ProfileWidth width) {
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
  Band band_0_1, band_1_2, all;
  for (const auto& p : points) {
    const Eigen::Vector3d q = p.cast<double>() - ref;
    const Eigen::Vector2d d = q.head<2>() - xy_mean;
    const Eigen::Vector2d xy(d.dot(major), d.dot(minor));
    all.xy.push_back(xy);
    const double above = q.z() - z_min;
    int s = f.height > 0.0 ? static_cast<int>(above / f.height * kProfileSlices) : 0;
    s = std::clamp(s, 0, kProfileSlices - 1);
    slices[static_cast<std::size_t>(s)].xy.push_back(xy);
    if (above < 1.0) {
      band_0_1.xy.push_back(xy);
    } else if (above < 2.0) {
      band_1_2.xy.push_back(xy);
    }
  }
  const Eigen::Vector2d centre = all.Centre(width);
  for (int s = 0; s < kProfileSlices; ++s) {
    const Band& b = slices[static_cast<std::size_t>(s)];
    const Eigen::Vector2d slice_centre = b.Centre(width);
    f.slice_width[static_cast<std::size_t>(s)] = b.Width(width, slice_centre);
    f.slice_fraction[static_cast<std::size_t>(s)] = b.Count() / n;
    if (b.Count() > 0) f.axis_wander = std::max(f.axis_wander, (slice_centre - centre).norm());
  }
  f.width_0_1m = band_0_1.Width(width);
  f.width_1_2m = band_1_2.Width(width);
  const StemCircle stem = FitStemAtBreastHeight(points);
  if (stem.valid) {
    f.stem_diameter = stem.diameter;
    f.stem_arc_deg = stem.arc_deg;
  }
  return f;
}

}  // namespace landmarker
