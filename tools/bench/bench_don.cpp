// bench_don: our normals + DoN against PCL 1.13 (NormalEstimationOMP +
// DifferenceOfNormalsEstimation) on an accumulated real KITTI map, the whole detection front
// end on it, and peak memory on a large tiled map.
//
//   bench_don [--pcl] [--map FILE] [--scans N]   timings, ratio and agreement (PCL part optional)
//   bench_don --memory [--points N]             Segment() on a tiled map of N (10M) points; maxrss
//
// The map: KITTI raw 2011_09_26_drive_0001 scans 0..N-1 (default 6) from ../shared/data moved
// into the ENU frame of the first OXTS fix (map_from_velo = map_from_imu * imu_from_velo; the
// sixth scan has no OXTS record and gets the fifth pose extrapolated at constant velocity). No
// deskew: this is a front-end benchmark, not a mapping one.
#include "landmarker/core/point_cloud.h"
#include "landmarker/geo/geodetic.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/segmentation/don.h"
#include "landmarker/segmentation/normals.h"
#include "landmarker/segmentation/outliers.h"
#include "landmarker/segmentation/segment.h"

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <omp.h>
#include <pcl/features/don.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace landmarker;
namespace fs = std::filesystem;

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// CPU time of the process (all threads) [s]: on a shared, loaded machine wall times inflate.
double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double PeakRssGiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / (1024.0 * 1024.0);  // ru_maxrss is in KiB
}

std::vector<double> ReadNumbers(const fs::path& path) {
  std::ifstream in(path);
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

/// "R: ..." / "T: ..." of a KITTI calibration file as an isometry.
Eigen::Isometry3d ReadRt(const fs::path& path) {
  std::ifstream in(path);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "R:") {
      for (int i = 0; i < 9; ++i) s >> t.linear()(i / 3, i % 3);
    } else if (key == "T:") {
      for (int i = 0; i < 3; ++i) s >> t.translation()[i];
    }
  }
  return t;
}

std::vector<Eigen::Vector3f> ReadKittiBin(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<float> raw((fs::file_size(path)) / sizeof(float));
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size() * sizeof(float)));
  std::vector<Eigen::Vector3f> points(raw.size() / 4);
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {raw[4 * i], raw[4 * i + 1], raw[4 * i + 2]};
  return points;
}

/// Scans 0..n-1 of the shared KITTI raw drive in the ENU frame of the first fix.
PointCloud AccumulateKittiMap(const fs::path& data, int scans, Eigen::Vector3d& first_sensor) {
  const fs::path date = data / "kitti_raw/2011_09_26";
  const fs::path drive = date / "2011_09_26_drive_0001_sync";
  const Eigen::Isometry3d velo_from_imu = ReadRt(date / "calib_imu_to_velo.txt");
  std::vector<Eigen::Isometry3d> map_from_imu;
  GeoPoint origin;
  for (int i = 0; i < scans; ++i) {
    const fs::path oxts = drive / fmt::format("oxts/data/{:010d}.txt", i);
    if (!fs::exists(oxts)) {
      // Constant-velocity extrapolation from the last two poses.
      const std::size_t k = map_from_imu.size();
      map_from_imu.push_back(map_from_imu[k - 1] * (map_from_imu[k - 2].inverse() * map_from_imu[k - 1]));
      continue;
    }
    const std::vector<double> v = ReadNumbers(oxts);
    const GeoPoint fix{v[0], v[1], v[2]};
    if (i == 0) origin = fix;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    pose.translation() = EnuFromGeodetic(origin, fix);
    map_from_imu.push_back(pose);
  }
  PointCloud map;
  for (int i = 0; i < scans; ++i) {
    const Eigen::Isometry3d map_from_velo = map_from_imu[static_cast<std::size_t>(i)] * velo_from_imu.inverse();
    if (i == 0) first_sensor = map_from_velo.translation();
    for (const auto& p : ReadKittiBin(drive / fmt::format("velodyne_points/data/{:010d}.bin", i))) {
      map.points.push_back((map_from_velo * p.cast<double>()).cast<float>());
    }
  }
  return map;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr ToPcl(const std::vector<Eigen::Vector3f>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) (*cloud)[i].getVector3fMap() = points[i];
  return cloud;
}

pcl::PointCloud<pcl::PointNormal>::Ptr PclNormals(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud,
                                                  double radius, const Eigen::Vector3d& vp) {
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>(false));
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::PointNormal> ne(omp_get_max_threads());
  ne.setInputCloud(cloud);
  ne.setSearchMethod(tree);
  ne.setRadiusSearch(radius);
  ne.setViewPoint(static_cast<float>(vp.x()), static_cast<float>(vp.y()), static_cast<float>(vp.z()));
  pcl::PointCloud<pcl::PointNormal>::Ptr normals(new pcl::PointCloud<pcl::PointNormal>);
  ne.compute(*normals);
  return normals;
}

double Agreement(const std::vector<float>& a, const std::vector<float>& b) {
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += std::abs(a[i] - b[i]) < 0.05f;
  return static_cast<double>(same) / static_cast<double>(std::max<std::size_t>(a.size(), 1));
}

int RunMemory(std::size_t target) {
  // A synthetic 10M-point map: the real KITTI map tiled with offsets (streets side by side).
  Eigen::Vector3d sensor;
  const fs::path data = LANDMARKER_DATA_DIR;
  PointCloud tile = AccumulateKittiMap(data, 6, sensor);
  if (tile.empty()) return 1;
  PointCloud map;
  map.points.reserve(target);
  Eigen::Vector3f lo = tile.points[0], hi = lo;
  for (const auto& p : tile.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector3f size = hi - lo;
  for (int k = 0; map.points.size() < target; ++k) {
    const Eigen::Vector3f offset((k % 4) * (size.x() + 5.0f), (k / 4) * (size.y() + 5.0f), 0.0f);
    for (const auto& p : tile.points) {
      if (map.points.size() >= target) break;
      map.points.push_back(p + offset);
    }
  }
  tile = PointCloud();
  std::printf("memory: tiled map of %zu points; peak RSS before segmentation %.2f GiB\n",
              map.size(), PeakRssGiB());
  const double t0 = Now();
  const SegmentationResult result = Segment(map, {});
  std::printf("memory: Segment() %.1f s, %zu clusters; peak RSS %.2f GiB (target < 3 GiB)\n",
              Now() - t0, result.clusters.size(), PeakRssGiB());
  return 0;
}

}  // namespace

/// Voxel-size tuning: wall and CPU time of our normals per cells_per_radius, and agreement of
/// the |DoN| they give with the exact reference.
void RunTuning(const PointCloud& map) {
  auto normals = [&](double radius, bool approx, int cells, double& wall, double& cpu) {
    NormalOptions o;
    o.radius = radius;
    o.approximate = approx;
    o.cells_per_radius = cells;
    const double w0 = Now(), c0 = CpuSeconds();
    auto n = EstimateNormals(map.points, o);
    wall = Now() - w0;
    cpu = CpuSeconds() - c0;
    return n;
  };
  double wall = 0, cpu = 0;
  const auto small_ref = normals(0.2, false, 2, wall, cpu);
  for (int cells : {1, 2, 3, 4, 6}) {
    normals(0.2, false, cells, wall, cpu);
    std::printf("tune: r=0.2 exact cells %d: %.2f s wall, %.2f s cpu\n", cells, wall, cpu);
  }
  const auto large_ref = normals(2.0, false, 4, wall, cpu);
  std::printf("tune: r=2.0 exact cells 4: %.2f s wall, %.2f s cpu\n", wall, cpu);
  std::vector<float> ref(map.size());
  for (std::size_t i = 0; i < map.size(); ++i) ref[i] = DonMagnitude(small_ref[i], large_ref[i], true);
  for (int cells : {4, 6, 8, 12, 16}) {
    const auto large = normals(2.0, true, cells, wall, cpu);
    std::vector<float> don(map.size());
    for (std::size_t i = 0; i < map.size(); ++i) don[i] = DonMagnitude(small_ref[i], large[i], true);
    std::size_t same = 0;
    for (std::size_t i = 0; i < map.size(); ++i) same += std::abs(don[i] - ref[i]) < 0.05f;
    std::printf("tune: r=2.0 approximate cells %d: %.2f s wall, %.2f s cpu, |DoN| agreement with exact %.4f\n",
                cells, wall, cpu, static_cast<double>(same) / map.size());
  }
}

int main(int argc, char** argv) {
  bool run_pcl = false, memory = false, tune = false;
  std::string map_file;
  int scans = 6;
  std::size_t memory_points = 10'000'000;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--pcl") run_pcl = true;
    else if (arg == "--memory") memory = true;
    else if (arg == "--tune") tune = true;
    else if (arg == "--map" && i + 1 < argc) map_file = argv[++i];
    else if (arg == "--scans" && i + 1 < argc) scans = std::stoi(argv[++i]);
    else if (arg == "--points" && i + 1 < argc) memory_points = std::stoull(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_don [--pcl] [--map FILE] [--scans N] | --memory [--points N]\n");
      return 2;
    }
  }
  if (memory) return RunMemory(memory_points);

  const fs::path data = LANDMARKER_DATA_DIR;
  Eigen::Vector3d sensor = Eigen::Vector3d::Zero();
  PointCloud map;
  if (!map_file.empty()) {
    map = ReadCloud(map_file);
  } else {
    if (!fs::exists(data / "kitti_raw")) {
      std::fprintf(stderr, "bench_don: real data not found in %s\n", data.c_str());
      return 1;
    }
    map = AccumulateKittiMap(data, scans, sensor);
  }
  std::printf("map: %zu points, %d threads\n", map.size(), omp_get_max_threads());
  if (tune) {
    RunTuning(map);
    return 0;
  }

  DonOptions don;  // r 0.2 / 2.0, threshold 0.25
  don.orientation = "viewpoint";  // PCL's rule, for a like-for-like comparison
  don.viewpoint = {sensor.x(), sensor.y(), sensor.z()};

  double t = Now(), c = CpuSeconds();
  const DonResult ours = ComputeDon(map.points, don);
  const double ours_s = Now() - t, ours_cpu = CpuSeconds() - c;
  std::printf("ours: normals r=%.1f %.2f s, r=%.1f %.2f s (approximate), DoN total %.2f s "
              "(%.2f s CPU), kept %zu\n",
              don.radius_small, ours.seconds_small, don.radius_large, ours.seconds_large, ours_s,
              ours_cpu, ours.kept.size());
  DonOptions exact = don;
  exact.approximate_large = false;
  t = Now();
  const DonResult ours_exact = ComputeDon(map.points, exact);
  const double exact_s = Now() - t;
  std::printf("ours exact: r=%.1f %.2f s; DoN total %.2f s; approximate vs exact agreement %.4f\n",
              exact.radius_large, ours_exact.seconds_large, exact_s,
              Agreement(ours.magnitude, ours_exact.magnitude));

  t = Now();
  c = CpuSeconds();
  const SegmentationResult segmentation = Segment(map, {});
  std::printf("segment (all stages, defaults): %.2f s (%.2f s CPU), %zu clusters\n", Now() - t,
              CpuSeconds() - c, segmentation.clusters.size());
  for (const auto& s : segmentation.stages) std::printf("  %-14s %7.2f s  %zu -> %zu\n", s.name.c_str(), s.seconds, s.input, s.output);

  if (auto out = std::getenv("BENCH_DON_WRITE_MAP")) {
    WriteCloud(out, map);
    std::printf("map written to %s\n", out);
  }
  if (!run_pcl) {
    std::printf("(PCL comparison skipped: pass --pcl, it takes about 6 minutes)\n");
    return 0;
  }
  auto cloud = ToPcl(map.points);
  t = Now();
  c = CpuSeconds();
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
  sor.setInputCloud(cloud);
  sor.setMeanK(20);
  sor.setStddevMulThresh(2.0);
  pcl::Indices pcl_kept;
  sor.filter(pcl_kept);
  const double pcl_sor_s = Now() - t, pcl_sor_cpu = CpuSeconds() - c;
  t = Now();
  c = CpuSeconds();
  const OutlierResult our_sor = RemoveOutliers(map.points, {});
  const double our_sor_s = Now() - t, our_sor_cpu = CpuSeconds() - c;
  std::size_t common = 0;
  {
    std::vector<char> in_pcl(map.size(), 0);
    for (int i : pcl_kept) in_pcl[static_cast<std::size_t>(i)] = 1;
    std::vector<char> in_ours(map.size(), 0);
    for (auto i : our_sor.kept) in_ours[i] = 1;
    for (std::size_t i = 0; i < map.size(); ++i) common += in_pcl[i] == in_ours[i];
  }
  std::printf("outliers: PCL %.2f s (%.2f s CPU, 1 thread), ours %.2f s (%.2f s CPU), ratio %.1fx "
              "wall, same decision for %.4f of points\n", pcl_sor_s, pcl_sor_cpu, our_sor_s,
              our_sor_cpu, pcl_sor_s / our_sor_s, static_cast<double>(common) / map.size());

  t = Now();
  c = CpuSeconds();
  auto pcl_small = PclNormals(cloud, don.radius_small, sensor);
  const double pcl_small_s = Now() - t;
  std::printf("pcl: normals r=%.1f %.2f s\n", don.radius_small, pcl_small_s);
  std::fflush(stdout);
  t = Now();
  auto pcl_large = PclNormals(cloud, don.radius_large, sensor);
  const double pcl_large_s = Now() - t;
  std::printf("pcl: normals r=%.1f %.2f s\n", don.radius_large, pcl_large_s);
  t = Now();
  pcl::DifferenceOfNormalsEstimation<pcl::PointXYZ, pcl::PointNormal, pcl::PointNormal> pcl_don;
  pcl_don.setInputCloud(cloud);
  pcl_don.setNormalScaleSmall(pcl_small);
  pcl_don.setNormalScaleLarge(pcl_large);
  pcl_don.initCompute();
  pcl::PointCloud<pcl::PointNormal> pcl_out;
  pcl::copyPointCloud(*cloud, pcl_out);
  pcl_don.computeFeature(pcl_out);
  const double pcl_don_s = Now() - t;
  const double pcl_total = pcl_small_s + pcl_large_s + pcl_don_s;
  const double pcl_cpu = CpuSeconds() - c;
  std::vector<float> pcl_magnitude(map.size());
  std::size_t pcl_kept_don = 0;
  for (std::size_t i = 0; i < map.size(); ++i) {
    pcl_magnitude[i] = pcl_out[i].curvature;
    pcl_kept_don += pcl_magnitude[i] > don.threshold;
  }
  auto normal_agreement = [&](const pcl::PointCloud<pcl::PointNormal>& ref, double radius, bool approx) {
    NormalOptions o;
    o.radius = radius;
    o.viewpoint = sensor;
    o.approximate = approx;
    const auto n = EstimateNormals(map.points, o);
    std::size_t same = 0;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const Eigen::Vector3f r = ref[i].getNormalVector3fMap();
      const bool both_nan = !n[i].allFinite() && !r.allFinite();
      same += both_nan || (n[i].allFinite() && r.allFinite() && n[i].dot(r) > 0.99f);
    }
    return static_cast<double>(same) / n.size();
  };
  std::printf("pcl: DoN total %.1f s (%.1f s CPU, kept %zu); ours %.2f s (%.2f s CPU): ratio %.0fx "
              "wall, %.0fx CPU\n", pcl_total, pcl_cpu, pcl_kept_don, ours_s, ours_cpu,
              pcl_total / ours_s, pcl_cpu / ours_cpu);
  std::printf("agreement |DoN| within 0.05: approximate %.4f, exact %.4f\n",
              Agreement(ours.magnitude, pcl_magnitude), Agreement(ours_exact.magnitude, pcl_magnitude));
  std::printf("normals within 8 deg of PCL's: r=%.1f %.4f, r=%.1f exact %.4f, approximate %.4f\n",
              don.radius_small, normal_agreement(*pcl_small, don.radius_small, false), don.radius_large,
              normal_agreement(*pcl_large, don.radius_large, false),
              normal_agreement(*pcl_large, don.radius_large, true));
  std::printf("peak RSS %.2f GiB\n", PeakRssGiB());
  return 0;
}
