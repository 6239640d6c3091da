#include "landmarker/dataset/kitti_odometry.h"

#include "landmarker/core/error.h"
#include "landmarker/dataset/calib_file.h"
#include "landmarker/dataset/frame_range.h"
#include "landmarker/dataset/image_size.h"
#include "landmarker/dataset/timestamps.h"
#include "landmarker/geo/pose.h"
#include "reader_util.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace landmarker {
namespace fs = std::filesystem;

std::vector<Eigen::Isometry3d> ReadKittiPoses(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open poses file");
  std::vector<Eigen::Isometry3d> poses;
  std::size_t line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    std::istringstream fields(line);
    std::vector<double> v;
    for (std::string token; fields >> token && v.size() < 13;) {
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (end != token.c_str() + token.size() || !std::isfinite(x)) {
        throw InputError(path.string(),
                         fmt::format("line {}: '{}' is not a number", line_number, token));
      }
      v.push_back(x);
    }
    if (v.empty()) continue;
    if (v.size() != 12) {
      throw InputError(
          path.string(),
          fmt::format("line {}: expected 12 numbers (a 3x4 pose), got {}", line_number, v.size()));
    }
    const Eigen::Matrix<double, 3, 4> M =
        Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(v.data());
    poses.push_back(MakeIsometry(
        CheckedRotation(M.leftCols<3>(), path.string(), fmt::format("line {}", line_number)),
        M.col(3)));
  }
  return poses;
}

std::vector<fs::path> KittiPoseCandidates(const fs::path& sequence) {
  const fs::path seq = sequence.filename().empty() ? sequence.parent_path() : sequence;
  const std::string id = seq.filename().string();
  return {seq.parent_path().parent_path() / "poses" / (id + ".txt"), seq / "poses.txt"};
}

// A function-try-block: every std::filesystem error met on the way becomes an InputError.
Drive OpenKittiOdometry(const fs::path& sequence, const DatasetOptions& dataset,
                        const PoseOptions& pose_options) try {
  const FrameRange range = ParseFrameRange(dataset.frames, "dataset.frames");
  const CalibFile calib = CalibFile::Read(sequence / "calib.txt");
  const Eigen::Isometry3d cam0_from_lidar = calib.Transform3x4("Tr");
  const auto times = ReadTimestampFile(sequence / "times.txt", TimestampFormat::kSeconds);

  fs::path poses_path = dataset.poses_file;
  if (poses_path.empty()) {
    for (const auto& candidate : KittiPoseCandidates(sequence)) {
      if (fs::exists(candidate)) {
        poses_path = candidate;
        break;
      }
    }
    if (poses_path.empty()) {
      throw InputError(sequence.string(),
                       fmt::format("no poses: expected {} or {}, or give --poses FILE",
                                   KittiPoseCandidates(sequence)[0].string(),
                                   KittiPoseCandidates(sequence)[1].string()));
    }
  }
  const auto cam0_poses = ReadKittiPoses(poses_path);  // cam0_first_from_cam0_i

  Drive drive;
  drive.kind = "kitti_odometry";
  drive.root = sequence;
  drive.source = sequence;
  drive.name =
      "sequence " +
      (sequence.filename().empty() ? sequence.parent_path() : sequence).filename().string();
  drive.body_frame = "lidar";
  drive.lidar.name = "velodyne";
  drive.lidar.read.format = "bin";
  drive.lidar.point_time = detail::ResolvePointTime(dataset.point_time, PointTimeSource::kNone);
  drive.lidar.rotation = ParseLidarRotation(dataset.lidar_rotation);
  drive.map_frame = "first_lidar";
  auto& skipped = drive.skipped;

  const auto scan_files = detail::ListNumberedFiles(sequence / "velodyne", ".bin");
  const auto label_files = detail::ListNumberedFiles(sequence / "labels", ".label");
  const auto count = static_cast<int>(times.size());
  // The first frame used defines the map: the first selected frame with a scan and a pose.
  int first = -1;
  for (const auto& [index, path] : scan_files) {
    if (range.Contains(index) && index < count && index < static_cast<int>(cam0_poses.size())) {
      first = index;
      break;
    }
  }
  if (first >= 0) {
    const Eigen::Isometry3d lidar_first_from_cam0_first =
        cam0_from_lidar.inverse() * cam0_poses[static_cast<std::size_t>(first)].inverse();
    std::int64_t last = std::numeric_limits<std::int64_t>::min();
    for (std::size_t i = 0; i < cam0_poses.size() && i < times.size(); ++i) {
      if (times[i] <= last) {
        skipped.push_back({"poses", static_cast<int>(i), "times.txt not increasing"});
        continue;
      }
      last = times[i];
      drive.trajectory.Add(times[i], lidar_first_from_cam0_first * cam0_poses[i] * cam0_from_lidar);
    }
    drive.map_frame_description =
        fmt::format("LiDAR frame of scan {} (x forward, y left, z up)", first);
  }
  drive.trajectory.set_limits(pose_options.limits());

  const auto half_sweep = static_cast<std::int64_t>(std::llround(dataset.sweep_period * 0.5e9));
  for (const auto& [index, path] : scan_files) {
    if (!range.Contains(index)) continue;
    if (index >= count) {
      skipped.push_back({drive.lidar.name, index, "no line in times.txt"});
      continue;
    }
    if (index >= static_cast<int>(cam0_poses.size())) {
      skipped.push_back({drive.lidar.name, index, "no line in " + poses_path.filename().string()});
      continue;
    }
    ScanFrame frame;
    frame.index = index;
    frame.path = path;
    frame.stamp_ns = times[static_cast<std::size_t>(index)];
    const bool timed = drive.lidar.point_time != PointTimeSource::kNone;
    frame.start_ns = frame.stamp_ns - (timed ? half_sweep : 0);
    frame.end_ns = frame.stamp_ns + (timed ? half_sweep : 0);
    if (const auto it = label_files.find(index); it != label_files.end())
      frame.label_path = it->second;
    if (!detail::SweepHasPoses(drive.trajectory, frame, drive.lidar.name, skipped)) continue;
    drive.scans.push_back(frame);
  }

  for (int cam = 0; cam < 4; ++cam) {
    const fs::path folder = sequence / fmt::format("image_{}", cam);
    const std::string key = fmt::format("P{}", cam);
    const auto files = detail::ListNumberedFiles(folder, ".png");
    if (files.empty() || !calib.Has(key)) continue;
    CameraStream camera;
    camera.model.name = fmt::format("image_{}", cam);
    Eigen::Vector3d t;
    DecomposeRectifiedProjection(calib.Matrix3x4(key), camera.model.K, t);
    camera.model.cam_from_lidar = MakeIsometry(Eigen::Matrix3d::Identity(), t) * cam0_from_lidar;
    // calib.txt has no image size: the first image defines it, the others are checked against it.
    const ImageSize size = ReadImageSize(files.begin()->second);
    camera.model.width = size.width;
    camera.model.height = size.height;
    for (const auto& [index, path] : files) {
      if (!range.Contains(index)) continue;
      if (index >= count) {
        skipped.push_back({camera.model.name, index, "no line in times.txt"});
        continue;
      }
      camera.frames.push_back({index, path, times[static_cast<std::size_t>(index)]});
    }
    if (dataset.check_image_size) detail::CheckImageSizes(camera, files.begin()->second.string());
    detail::DropImagesWithoutPose(drive.trajectory, camera, skipped);
    drive.cameras.push_back(std::move(camera));
  }
  return drive;
} catch (const fs::filesystem_error& e) {
  throw detail::UnreadablePath(sequence, e);
}

}  // namespace landmarker
