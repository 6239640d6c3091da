// bench_features: ESF time per object, ours vs PCL's ESFEstimation side by side on the same
// clouds (synthetic sizes, and the real DALES objects when present, with the L1 distance between
// the two descriptors), then the throughput of features + forest classification.
//   build-*/bench_features [--objects N] [--model FILE]
// Plain main(); run on demand, never in CI. Timings are wall-clock on this machine.
#include "landmarker/classify/forest.h"
#include "landmarker/classify/training_samples.h"
#include "landmarker/core/log.h"
#include "landmarker/features/esf.h"
#include "landmarker/features/object_features.h"

#include <omp.h>
#include <pcl/features/esf.h>
#include <pcl/point_types.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

using namespace landmarker;

namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

PointCloud SyntheticObject(int kind, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PointCloud c;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * u(rng);
    if (kind == 0) {  // pole
      c.points.emplace_back(0.1 * std::cos(a), 0.1 * std::sin(a), 4.0 * u(rng));
    } else if (kind == 1) {  // crown
      const double z = 2 * u(rng) - 1, r = std::sqrt(1 - z * z);
      c.points.emplace_back(2 * r * std::cos(a), 2 * r * std::sin(a), 4 + 2 * z);
    } else {  // wall
      c.points.emplace_back(5 * u(rng), 0.02 * u(rng), 3 * u(rng));
    }
  }
  return c;
}

std::array<float, kEsfSize> PclEsf(const PointCloud& c) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr input(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : c.points) input->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::ESFEstimation<pcl::PointXYZ, pcl::ESFSignature640> esf;
  esf.setInputCloud(input);
  pcl::PointCloud<pcl::ESFSignature640> out;
  esf.compute(out);
  std::array<float, kEsfSize> h{};
  std::copy(out[0].histogram, out[0].histogram + kEsfSize, h.begin());
  return h;
}

// Side by side on the same clouds, single-threaded: ms per object and the mean L1 distance.
void CompareEsf(const std::string& label, const std::vector<PointCloud>& clouds) {
  std::vector<std::array<float, kEsfSize>> ours(clouds.size()), theirs(clouds.size());
  auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < clouds.size(); ++i) ours[i] = ComputeEsf(clouds[i].points).histogram;
  const double ours_ms = Seconds(t0) / clouds.size() * 1e3;
  t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < clouds.size(); ++i) theirs[i] = PclEsf(clouds[i]);
  const double pcl_ms = Seconds(t0) / clouds.size() * 1e3;
  double l1 = 0;
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    for (int b = 0; b < kEsfSize; ++b) l1 += std::abs(double(ours[i][b]) - double(theirs[i][b]));
  }
  std::printf("%-26s %6zu %10.2f %10.2f %7.2fx %9.3f\n", label.c_str(), clouds.size(), ours_ms,
              pcl_ms, pcl_ms / ours_ms, l1 / clouds.size());
}

}  // namespace

int main(int argc, char** argv) {
  int objects = 60;
  std::string model_path;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--objects") == 0) objects = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--model") == 0) model_path = argv[i + 1];
  }
  SetLogLevel(LogLevel::kWarn);
  std::printf("ESF, 20000 triplets, one thread (L1 = mean |ours - PCL| over the 640 bins, sum 1 each)\n");
  std::printf("%-26s %6s %10s %10s %8s %9s\n", "objects", "count", "ours [ms]", "PCL [ms]", "speedup",
              "L1");
  for (int n : {100, 1000, 10000, 50000}) {
    std::vector<PointCloud> clouds;
    for (int i = 0; i < objects; ++i) clouds.push_back(SyntheticObject(i % 3, n, 100 + i));
    CompareEsf("synthetic, " + std::to_string(n) + " points", clouds);
  }
  const std::filesystem::path dales = std::filesystem::path(LANDMARKER_DATA_DIR) / "dales_objects";
  std::vector<PointCloud> real;
  if (std::filesystem::is_directory(dales)) {
    for (auto& o : LoadSamples(ParseSampleSpec("dales:" + dales.string()), {})) {
      if (o.cloud.size() >= 3) real.push_back(std::move(o.cloud));
    }
    CompareEsf("DALES objects (real)", real);
  } else {
    std::printf("DALES objects not found at %s: skipped\n", dales.string().c_str());
  }

  // Features + classification throughput.
  if (model_path.empty()) model_path = DefaultForestModelPath().string();
  if (!std::filesystem::exists(model_path)) {
    std::printf("no model at %s: classification throughput skipped\n", model_path.c_str());
    return 0;
  }
  const ForestModel model = LoadForestModel(model_path);
  std::vector<PointCloud> clouds = real;
  if (clouds.empty()) {
    for (int i = 0; i < objects * 3; ++i) clouds.push_back(SyntheticObject(i % 3, 1000, 500 + i));
  }
  std::printf("\nfeatures (%s, %d triplets) + forest (%d trees) of %zu %s objects\n",
              model.feature_layout().c_str(), model.feature_options().esf_samples,
              model.forest_options().trees, clouds.size(), real.empty() ? "synthetic" : "DALES");
  const int max_threads = omp_get_max_threads();
  for (int threads : {1, max_threads}) {
    omp_set_num_threads(threads);
    auto t0 = std::chrono::steady_clock::now();
    const auto features = ComputeObjectFeatures(clouds, model.feature_options());
    const double s_features = Seconds(t0);
    t0 = std::chrono::steady_clock::now();
    const auto scores = ClassifyFeatures(model, features);
    const double s_forest = Seconds(t0);
    std::printf("  %d thread(s): features %.3f s, forest %.3f s -> %.0f objects/s\n", threads,
                s_features, s_forest, clouds.size() / (s_features + s_forest));
    if (scores.size() != clouds.size()) return 1;
    if (threads == max_threads) break;
  }
  return 0;
}
