#include "landmarker/features/object_features.h"

#include "landmarker/core/cancel.h"
#include "landmarker/features/eigen_features.h"
#include "landmarker/features/esf.h"
#include "landmarker/features/shape_features.h"

#include <fmt/format.h>

#include <cmath>

namespace landmarker {
namespace {

constexpr const char* kEigenNames[] = {"linearity",  "planarity",   "scattering",
                                       "omnivariance", "anisotropy", "eigenentropy",
                                       "change_of_curvature"};
constexpr int kEigenCount = 7;

std::vector<std::string> BuildNames() {
  std::vector<std::string> names;
  for (int i = 0; i < kEsfSize; ++i) names.push_back(fmt::format("esf_{:03d}", i));
  for (const char* name : kEigenNames) names.emplace_back(name);
  for (const char* name : {"height", "extent_major", "extent_minor", "verticality", "log_points"}) {
    names.emplace_back(name);
  }
  for (int s = 0; s < kProfileSlices; ++s) names.push_back(fmt::format("slice_width_{}", s));
  for (int s = 0; s < kProfileSlices; ++s) names.push_back(fmt::format("slice_fraction_{}", s));
  for (const char* name :
       {"axis_wander", "width_0_1m", "width_1_2m", "stem_diameter", "stem_arc_deg", "esf_valid"}) {
    names.emplace_back(name);
  }
  return names;
}

std::vector<Eigen::Vector3f> FinitePoints(const PointCloud& cloud) {
  std::vector<Eigen::Vector3f> points;
  points.reserve(cloud.size());
  for (const auto& p : cloud.points) {
    if (p.allFinite()) points.push_back(p);
  }
  return points;
}

}  // namespace

const std::vector<std::string>& FeatureNames() {
  static const std::vector<std::string> names = BuildNames();
  return names;
}

std::size_t FeatureCount() { return FeatureNames().size(); }

std::size_t EsfValidFeatureIndex() { return FeatureCount() - 1; }

const std::string& FeatureLayout() {
  static const std::string layout =
      fmt::format("esf{}+eigen{}+geom{}/v1", kEsfSize, kEigenCount,
                  FeatureCount() - static_cast<std::size_t>(kEsfSize + kEigenCount));
  return layout;
}

std::vector<float> ComputeObjectFeatures(const PointCloud& object, const FeatureOptions& options) {
  const std::vector<Eigen::Vector3f> points = FinitePoints(object);
  std::vector<float> f;
  f.reserve(FeatureCount());

  EsfOptions esf_options;
  esf_options.samples = options.esf_samples;
  esf_options.seed = static_cast<std::uint64_t>(options.esf_seed);
  const EsfResult esf = ComputeEsf(points, esf_options);
  f.insert(f.end(), esf.histogram.begin(), esf.histogram.end());

  const EigenFeatures e = ComputeEigenFeatures(points);
  for (double v : {e.linearity, e.planarity, e.scattering, e.omnivariance, e.anisotropy,
                   e.eigenentropy, e.change_of_curvature}) {
    f.push_back(static_cast<float>(v));
  }

  const ShapeFeatures s = ComputeShapeFeatures(
      points, options.profile_width == "median" ? ProfileWidth::kMedian : ProfileWidth::kRms);
  for (double v : {s.height, s.extent_major, s.extent_minor, s.verticality, s.log_points}) {
    f.push_back(static_cast<float>(v));
  }
  for (double v : s.slice_width) f.push_back(static_cast<float>(v));
  for (double v : s.slice_fraction) f.push_back(static_cast<float>(v));
  for (double v : {s.axis_wander, s.width_0_1m, s.width_1_2m, s.stem_diameter, s.stem_arc_deg}) {
    f.push_back(static_cast<float>(v));
  }
  f.push_back(esf.valid ? 1.0f : 0.0f);
  return f;
}

std::vector<std::vector<float>> ComputeObjectFeatures(const std::vector<PointCloud>& objects,
                                                      const FeatureOptions& options) {
  ThrowIfCancelled();
  std::vector<std::vector<float>> rows(objects.size());
  const long long n = static_cast<long long>(objects.size());
  // Each row depends only on its object, so the result is independent of the schedule.
#pragma omp parallel for schedule(dynamic, 1)
  for (long long i = 0; i < n; ++i) {
    if (CancelRequested()) continue;
    rows[static_cast<std::size_t>(i)] =
        ComputeObjectFeatures(objects[static_cast<std::size_t>(i)], options);
  }
  ThrowIfCancelled();
  return rows;
}

}  // namespace landmarker
