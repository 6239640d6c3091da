#include "landmarker/segmentation/don.h"

#include "landmarker/segmentation/normals.h"

#include <chrono>
#include <cmath>

namespace landmarker {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

float DonMagnitude(const Eigen::Vector3f& n_small, const Eigen::Vector3f& n_large,
                   bool consistent) {
  if (!n_small.allFinite() || !n_large.allFinite()) return 0.0f;
  const bool flip = consistent && n_small.dot(n_large) < 0.0f;
  const Eigen::Vector3f large = flip ? Eigen::Vector3f(-n_large) : n_large;
  return 0.5f * (n_small - large).norm();
}

DonResult ComputeDon(const std::vector<Eigen::Vector3f>& points, const DonOptions& options) {
  DonResult result;
  const Eigen::Vector3d viewpoint =
      options.viewpoint.size() == 3
          ? Eigen::Vector3d(options.viewpoint[0], options.viewpoint[1], options.viewpoint[2])
          : Eigen::Vector3d::Zero();
  auto start = std::chrono::steady_clock::now();
  NormalOptions small;
  small.radius = options.radius_small;
  small.viewpoint = viewpoint;
  const bool small_lines = options.small_line_linearity < 1.0;
  const NormalsAndShape shape_small = small_lines ? EstimateNormalsAndShape(points, small)
                                                  : NormalsAndShape{EstimateNormals(points, small), {}, {}};
  const std::vector<Eigen::Vector3f>& n_small = shape_small.normals;
  result.seconds_small = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  NormalOptions large;
  large.radius = options.radius_large;
  large.viewpoint = viewpoint;
  large.approximate = options.approximate_large;
  const bool lines = options.line_linearity < 1.0;
  NormalsAndShape shape_large = lines ? EstimateNormalsAndShape(points, large)
                                      : NormalsAndShape{EstimateNormals(points, large), {}, {}};
  const std::vector<Eigen::Vector3f>& n_large = shape_large.normals;
  result.seconds_large = SecondsSince(start);

  const bool consistent = options.orientation != "viewpoint";
  result.magnitude.resize(points.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(points.size()); ++i) {
    const auto k = static_cast<std::size_t>(i);
    result.magnitude[k] = DonMagnitude(n_small[k], n_large[k], consistent);
  }
  const float min_axis_z = static_cast<float>(std::cos(options.line_max_tilt_deg * M_PI / 180.0));
  const auto is_vertical_line = [&](const NormalsAndShape& shape, double min_linearity, std::size_t i) {
    return shape.linearity[i] >= min_linearity && shape.axis_vertical[i] >= min_axis_z;
  };
  const auto on_vertical_line = [&](std::size_t i) {
    return (lines && is_vertical_line(shape_large, options.line_linearity, i)) ||
           (small_lines && is_vertical_line(shape_small, options.small_line_linearity, i));
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (result.magnitude[i] > options.threshold) {
      result.kept.push_back(static_cast<std::uint32_t>(i));
    } else if (on_vertical_line(i)) {
      result.kept.push_back(static_cast<std::uint32_t>(i));
      ++result.kept_as_line;
    }
  }
  return result;
}

}  // namespace landmarker
