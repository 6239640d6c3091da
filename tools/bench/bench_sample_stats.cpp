// bench_sample_stats: how training sources differ. For each --samples KIND:PATH (the kinds of
// `landmarker train`), the objects it yields with the default settings and, per class, the
// median of the geometric and eigenvalue features the forest sees. Large gaps between a
// simulated and a real source for the same class are what keeps a model trained on one from
// working on the other.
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
                                    "planarity",  "scattering", "axis_wander", "stem_diam"};
constexpr int kColumnCount = sizeof(kColumns) / sizeof(kColumns[0]);

std::array<double, kColumnCount> Describe(const PointCloud& cloud) {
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
          s.stem_diameter};
}

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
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
        const auto row = Describe(o.cloud);
        auto& columns = by_class[o.class_name];
        for (int c = 0; c < kColumnCount; ++c)
          columns[static_cast<std::size_t>(c)].push_back(row[static_cast<std::size_t>(c)]);
      }
      for (const auto& [name, columns] : by_class) {
        std::printf("%-52s %-6s %5zu", argv[a], name.c_str(), columns[0].size());
        for (const auto& column : columns) std::printf(" %11.4g", Median(column));
        std::printf("\n");
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sample_stats: %s\n", e.what());
    return 1;
  }
  return 0;
}
