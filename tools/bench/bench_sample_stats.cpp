// bench_sample_stats: how training sources differ. For each --samples KIND:PATH (the kinds of
// `landmarker train`), the objects it yields with the default settings and, per class, the
// median of the geometric and eigenvalue features the forest sees. Large gaps between a
// simulated and a real source for the same class are what keeps a model trained on one from
// working on the other. `range_std` (single scans only, where the sensor is at the origin) is
// the spread of the middle 60 % of the object's height along the line of sight: range noise,
// which the simulator draws as `sim.lidar.range_noise`.
//   build/bench_sample_stats KIND:PATH...
//   e.g. build/bench_sample_stats scans:../shared/data/semantickitti_seq07
//        sim:build/default_model_drives/sim2@10
// Plain main(); run on demand, never in CI.
#include "landmarker/classify/training_samples.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/features/eigen_features.h"
#include "landmarker/features/shape_features.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <string>
#include <vector>

using namespace landmarker;

namespace {

// Feature columns, in print order.
constexpr const char* kColumns[] = {"points",     "height",     "ext_major",  "ext_minor",
                                    "width_0_1m", "width_1_2m", "tilt_deg",   "linearity",
                                    "planarity",  "scattering", "axis_wander", "stem_diam",
                                    "range_std"};
constexpr int kColumnCount = sizeof(kColumns) / sizeof(kColumns[0]);

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Standard deviation along the line of sight from the sensor (world 0) to the object's median
// xy, over the points between 20 % and 80 % of its height: the middle, where a pole is its bare
// shaft. NaN for fewer than 5 such points.
double LineOfSightSpread(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& points) {
  if (points.empty()) return NAN;
  auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
                                      [](const auto& a, const auto& b) { return a.z() < b.z(); });
  const double z0 = lo->z(), height = hi->z() - lo->z();
  std::vector<Eigen::Vector2d> middle;
  for (const auto& p : points) {
    if (p.z() > z0 + 0.2 * height && p.z() < z0 + 0.8 * height) {
      middle.push_back(cloud.origin.head<2>() + p.head<2>().cast<double>());
    }
  }
  if (middle.size() < 5) return NAN;
  std::vector<double> xs, ys;
  for (const auto& q : middle) {
    xs.push_back(q.x());
    ys.push_back(q.y());
  }
  const Eigen::Vector2d centre(Median(xs), Median(ys));
  if (centre.norm() < 1e-6) return NAN;
  const Eigen::Vector2d sight = centre.normalized();
  double sum = 0, sum2 = 0;
  for (const auto& q : middle) {
    const double d = (q - centre).dot(sight);
    sum += d;
    sum2 += d * d;
  }
  const double n = static_cast<double>(middle.size()), mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

std::array<double, kColumnCount> Describe(const PointCloud& cloud, bool single_scan) {
  std::vector<Eigen::Vector3f> points;
  for (const auto& p : cloud.points) {
    if (p.allFinite()) points.push_back(p);
  }
  const ShapeFeatures s = ComputeShapeFeatures(points);
  const EigenFeatures e = ComputeEigenFeatures(points);
  return {static_cast<double>(points.size()),
          s.height,
          s.extent_major,
          s.extent_minor,
          s.width_0_1m,
          s.width_1_2m,
          s.verticality,
          e.linearity,
          e.planarity,
          e.scattering,
          s.axis_wander,
          s.stem_diameter,
          single_scan ? LineOfSightSpread(cloud, points) : NAN};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr,
                 "usage: bench_sample_stats KIND:PATH...  (kinds as in landmarker train --help)\n");
    return argc < 2 ? 2 : 0;
  }
  SetLogLevel(LogLevel::kWarn);
  try {
    std::printf("%-52s %-6s %5s", "source", "class", "count");
    for (const char* c : kColumns) std::printf(" %11s", c);
    std::printf("\n");
    for (int a = 1; a < argc; ++a) {
      const SampleSpec spec = ParseSampleSpec(argv[a]);
      const std::vector<LabelledObject> objects =
          LoadSamples(spec, SampleOptions{}, ScanClusterSource{});
      std::map<std::string, std::array<std::vector<double>, kColumnCount>> by_class;
      for (const auto& o : objects) {
        const auto row = Describe(o.cloud, spec.kind == "scans");
        auto& columns = by_class[o.class_name];
        for (int c = 0; c < kColumnCount; ++c)
          columns[static_cast<std::size_t>(c)].push_back(row[static_cast<std::size_t>(c)]);
      }
      for (const auto& [name, columns] : by_class) {
        std::printf("%-52s %-6s %5zu", argv[a], name.c_str(), columns[0].size());
        for (const auto& column : columns) {
          std::vector<double> finite;
          for (double v : column) {
            if (std::isfinite(v)) finite.push_back(v);
          }
          std::printf(" %11.4g", Median(finite));
        }
        std::printf("\n");
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sample_stats: %s\n", e.what());
    return 1;
  }
  return 0;
}
