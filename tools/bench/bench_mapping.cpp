// bench_mapping: map-building speed on real KITTI scans. The shared drive's 10 velodyne scans
// are repeated to N sweeps (default 100) along a synthetic straight 13 m/s trajectory, then
// accumulated with the default mapping options (deskew on, 5 cm voxels), first stage by stage
// (read, crop, deskew + transform, voxel insert) and then through BuildMap end to end.
// With --sim DIR (a `landmarker simulate` output) it instead reports how far the labelled
// landmark points of every scan land from the exact ground-truth surfaces in the map frame, with
// deskew on and off (RMS and 95th percentile).
// usage: bench_mapping [SCANS] [DATA_DIR]
//        bench_mapping --sim DIR [--set dataset.KEY=VALUE ...]
#include "landmarker/core/log.h"
#include "landmarker/core/progress.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/geo/pose.h"
#include "landmarker/mapping/deskew.h"
#include "landmarker/mapping/map_builder.h"
#include "landmarker/mapping/scan_filter.h"
#include "landmarker/mapping/voxel_grid.h"
#include "landmarker/sim/ground_truth.h"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using landmarker::Drive;

namespace {

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

Drive RepeatedDrive(const fs::path& velodyne, int count) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(velodyne)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  Drive drive;
  drive.name = fmt::format("{} KITTI scans, repeated", count);
  drive.kind = "kitti_raw";
  drive.source = velodyne;
  drive.lidar.read.format = "bin";
  drive.lidar.point_time = landmarker::PointTimeSource::kAzimuth;
  drive.lidar.rotation = landmarker::LidarRotation::kClockwise;
  drive.trajectory.set_limits({200'000'000, 100'000'000});
  for (int i = 0; i <= count; ++i) {
    const double t = 0.1 * i;
    drive.trajectory.Add(
        static_cast<std::int64_t>(std::llround(t * 1e9)),
        landmarker::MakeIsometry(landmarker::RotationFromRollPitchYaw(0, 0, 0.05 * t),
                                 {13.0 * t, 0, 0}));
  }
  for (int i = 0; i < count; ++i) {
    landmarker::ScanFrame frame;
    frame.index = i;
    frame.path = files[static_cast<std::size_t>(i) % files.size()];
    frame.stamp_ns = 100'000'000LL * i + 50'000'000;
    frame.start_ns = frame.stamp_ns - 50'000'000;
    frame.end_ns = frame.stamp_ns + 50'000'000;
    drive.scans.push_back(frame);
  }
  return drive;
}

// Distances of labelled points to their landmark's true surface, per deskew setting.
int SimulatedDriveAccuracy(const fs::path& root, const std::vector<std::string>& sets) {
  landmarker::DatasetOptions dataset;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    const std::string key = s.substr(0, eq),
                      value = eq == std::string::npos ? "" : s.substr(eq + 1);
    if (key == "dataset.lidar_rotation")
      dataset.lidar_rotation = value;
    else if (key == "dataset.point_time")
      dataset.point_time = value;
    else
      fmt::print(stderr, "ignored: {}\n", s);
  }
  fs::path drive_dir = root;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_directory() && e.path().filename() == "velodyne_points")
      drive_dir = e.path().parent_path();
  }
  const Drive drive = landmarker::OpenDrive(drive_dir, dataset);
  const auto geometry =
      landmarker::sim::ReadLandmarkGeometry(root / "ground_truth" / "objects.json");
  const landmarker::PoseAtTime pose_at = [&](std::int64_t t) {
    return landmarker::MapFromLidarAt(drive, t);
  };
  for (const bool deskew : {true, false}) {
    std::vector<double> d;
    for (const auto& frame : drive.scans) {
      landmarker::PointCloud scan = landmarker::LoadScan(drive, frame);
      if (!scan.has_label()) {
        fmt::print(stderr, "{}: no labels\n", frame.path.string());
        return 2;
      }
      const std::vector<std::uint32_t> labels = scan.label;
      const auto moved = landmarker::TransformSweep(scan, frame.stamp_ns, pose_at,
                                                    Eigen::Vector3d::Zero(), deskew);
      if (moved.dropped > 0) continue;
      for (std::size_t i = 0; i < moved.cloud.size(); ++i) {
        const int id = static_cast<int>(labels[i] >> 16);
        if (id == 0 || !geometry.Find(id)) continue;
        d.push_back(landmarker::sim::DistanceToLandmarkSurface(
            geometry, id, moved.cloud.points[i].cast<double>()));
      }
    }
    double sum = 0;
    for (double x : d) sum += x * x;
    std::sort(d.begin(), d.end());
    fmt::print(
        "deskew {:3}: {} landmark points of {} scans, RMS distance to the true surface {:.4f} m, "
        "p95 {:.4f} m\n",
        deskew ? "on" : "off", d.size(), drive.scans.size(),
        d.empty() ? 0.0 : std::sqrt(sum / d.size()), d.empty() ? 0.0 : d[d.size() * 95 / 100]);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 && std::string(argv[1]) == "--sim") {
    std::vector<std::string> sets;
    for (int i = 3; i + 1 < argc; i += 2) {
      if (std::string(argv[i]) == "--set") sets.push_back(argv[i + 1]);
    }
    landmarker::SetProgressMode(landmarker::ProgressMode::kNone);
    return SimulatedDriveAccuracy(argv[2], sets);
  }
  const int count = argc > 1 ? std::max(1, std::atoi(argv[1])) : 100;
  const fs::path data =
      argc > 2 ? fs::path(argv[2])
               : fs::path(std::getenv("LANDMARKER_DATA") ? std::getenv("LANDMARKER_DATA")
                                                         : LANDMARKER_DATA_DIR);
  const fs::path velodyne =
      data / "kitti_raw/2011_09_26/2011_09_26_drive_0001_sync/velodyne_points/data";
  if (!fs::is_directory(velodyne)) {
    fmt::print(stderr, "bench_mapping: {} not found (give DATA_DIR or set LANDMARKER_DATA)\n",
               velodyne.string());
    return 2;
  }
  landmarker::SetProgressMode(landmarker::ProgressMode::kNone);
  const Drive drive = RepeatedDrive(velodyne, count);
  const landmarker::MappingOptions options;
  const double n = count;

  // Stage by stage.
  {
    double read = 0, crop = 0, transform = 0, voxel = 0;
    std::size_t points = 0;
    landmarker::VoxelAccumulator grid(options.voxel_size);
    const landmarker::PoseAtTime pose_at = [&](std::int64_t t) {
      return landmarker::MapFromLidarAt(drive, t);
    };
    for (const auto& frame : drive.scans) {
      auto t0 = Clock::now();
      landmarker::PointCloud scan = landmarker::LoadScan(drive, frame);
      auto t1 = Clock::now();
      scan = landmarker::CropScan(scan, options.ego_box, options.max_range);
      auto t2 = Clock::now();
      auto moved =
          landmarker::TransformSweep(scan, frame.stamp_ns, pose_at, Eigen::Vector3d::Zero(), true);
      auto t3 = Clock::now();
      grid.Add(moved.cloud, static_cast<std::uint32_t>(frame.index));
      auto t4 = Clock::now();
      read += Seconds(t0, t1), crop += Seconds(t1, t2), transform += Seconds(t2, t3),
          voxel += Seconds(t3, t4);
      points += moved.cloud.size();
    }
    fmt::print("scans {}, points kept {} ({:.0f} per scan), voxels {}\n", count, points, points / n,
               grid.voxel_count());
    fmt::print(
        "per scan: read {:.1f} ms, crop {:.1f} ms, deskew+transform {:.1f} ms, voxel insert {:.1f} "
        "ms\n",
        1e3 * read / n, 1e3 * crop / n, 1e3 * transform / n, 1e3 * voxel / n);
  }

  // End to end.
  const auto start = Clock::now();
  const landmarker::MapBuildResult result = landmarker::BuildMap(drive, options);
  const double total = Seconds(start, Clock::now());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  fmt::print(
      "BuildMap: {} scans in {:.2f} s = {:.3f} s per scan; map {} points; peak RSS {:.0f} MiB\n",
      count, total, total / n, result.map.size(), usage.ru_maxrss / 1024.0);
  return 0;
}
