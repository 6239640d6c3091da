#include "landmarker/dataset/drive.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/dataset/frame_range.h"
#include "landmarker/dataset/kitti_odometry.h"
#include "landmarker/dataset/kitti_raw.h"
#include "landmarker/dataset/rig.h"
#include "landmarker/dataset/timestamps.h"
#include "reader_util.h"

#include <fmt/format.h>

#include <cstring>
#include <map>
#include <tuple>

namespace landmarker {
namespace fs = std::filesystem;

const CameraStream* Drive::FindCamera(const std::string& camera_name) const {
  for (const auto& c : cameras) {
    if (c.model.name == camera_name) return &c;
  }
  return nullptr;
}

// A function-try-block: every std::filesystem error met on the way becomes an InputError.
std::string DetectDriveKind(const fs::path& input) try {
  std::error_code ec;
  if (!fs::exists(input, ec)) {
    // exists() clears ec for a path that is not there; what is left (a name over NAME_MAX, a
    // folder without permission) is not "no such file".
    if (ec) throw InputError(input.string(), "cannot be looked up: " + ec.message());
    throw InputError(input.string(), "no such file or folder");
  }
  if (fs::is_regular_file(input)) {
    const std::string ext = input.extension().string();
    if (ext == ".yaml" || ext == ".yml") return "rig";
    throw InputError(input.string(), "not a drive: expected a folder or a rig .yaml file");
  }
  if (fs::exists(input / "rig.yaml")) return "rig";
  if (fs::is_directory(input / "velodyne_points") || fs::is_directory(input / "oxts"))
    return "kitti_raw";
  if (fs::exists(input / "calib.txt") &&
      (fs::is_directory(input / "velodyne") || fs::exists(input / "times.txt"))) {
    return "kitti_odometry";
  }
  if (fs::exists(input / "calib_cam_to_cam.txt")) return "kitti_raw";  // a date folder
  throw InputError(
      input.string(),
      "cannot tell the drive kind: expected a KITTI raw drive (velodyne_points/, oxts/), a "
      "KITTI odometry sequence (calib.txt, times.txt, velodyne/) or a rig.yaml");
} catch (const fs::filesystem_error& e) {
  throw detail::UnreadablePath(input, e);
}

Drive OpenDrive(const fs::path& input, const DatasetOptions& dataset, const PoseOptions& poses) {
  PoseOptions checked = poses;
  if (const auto problems = checked.Check(); !problems.empty()) {
    throw ConfigError(fmt::format("poses.{}", fmt::join(problems, "; poses.")));
  }
  ParseFrameRange(dataset.frames, "dataset.frames");  // fail early on a malformed range
  const std::string kind = dataset.kind == "auto" ? DetectDriveKind(input) : dataset.kind;
  Drive drive;
  if (kind == "kitti_raw") {
    drive = OpenKittiRaw(input, dataset, poses);
  } else if (kind == "kitti_odometry") {
    drive = OpenKittiOdometry(input, dataset, poses);
  } else if (kind == "rig") {
    drive = OpenRig(input, dataset, poses);
  } else {
    throw ConfigError(fmt::format("dataset.kind: unknown kind '{}'", kind));
  }
  for (const auto& line : SummarizeSkipped(drive.skipped))
    LogInfo("{}: skipped {}", drive.name, line);
  return drive;
}

PointCloud LoadScan(const Drive& drive, const ScanFrame& frame) {
  CloudReadResult read = ReadCloudFile(frame.path, drive.lidar.read);
  PointCloud& cloud = read.cloud;
  switch (drive.lidar.point_time) {
    case PointTimeSource::kNone:
      cloud.time.clear();
      break;
    case PointTimeSource::kAzimuth:
      StampPointsByAzimuth(cloud, frame.start_ns, frame.end_ns, frame.stamp_ns,
                           drive.lidar.rotation);
      break;
    case PointTimeSource::kFileRelative:
    case PointTimeSource::kFileAbsolute: {
      if (!cloud.has_time())
        throw InputError(frame.path.string(),
                         "the rig declares per-point time but the file has no time field");
      const double shift = drive.lidar.point_time == PointTimeSource::kFileRelative
                               ? static_cast<double>(frame.start_ns - frame.stamp_ns) * 1e-9
                               : -static_cast<double>(frame.stamp_ns) * 1e-9;
      for (double& t : cloud.time) t += shift;
      break;
    }
  }
  if (!frame.label_path.empty()) {
    const std::string bytes = ReadFileToString(frame.label_path);
    if (bytes.size() != read.points_in_file * 4 || read.invalid_points > 0) {
      LogWarn("{}: {} labels for {} points ({} invalid dropped): labels ignored",
              frame.label_path.string(), bytes.size() / 4, read.points_in_file,
              read.invalid_points);
    } else {
      cloud.label.resize(cloud.size());
      std::memcpy(cloud.label.data(), bytes.data(), bytes.size());
    }
  }
  return std::move(read.cloud);
}

std::optional<Eigen::Isometry3d> MapFromLidarAt(const Drive& drive, std::int64_t t_ns) {
  const auto map_from_body = drive.trajectory.PoseAt(t_ns);
  if (!map_from_body) return std::nullopt;
  return *map_from_body * drive.body_from_lidar;
}

std::optional<Eigen::Isometry3d> CamFromMapAt(const Drive& drive, const CameraStream& camera,
                                              std::int64_t t_ns) {
  const auto map_from_lidar = MapFromLidarAt(drive, t_ns);
  if (!map_from_lidar) return std::nullopt;
  return camera.model.cam_from_lidar * map_from_lidar->inverse();
}

std::optional<Eigen::Isometry3d> CamFromMapAt(const Drive& drive, const CameraStream& camera,
                                              const ImageFrame& frame) {
  return CamFromMapAt(drive, camera, ExposureTime(camera, frame));
}

std::vector<std::string> SummarizeSkipped(const std::vector<SkippedFrame>& skipped) {
  // (stream, reason) -> sorted frame numbers, in order of first appearance.
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::vector<int>> groups;
  for (const auto& s : skipped) {
    auto key = std::make_pair(s.stream, s.reason);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(s.index);
  }
  std::vector<std::string> lines;
  for (const auto& key : order) {
    auto& indices = groups[key];
    std::sort(indices.begin(), indices.end());
    std::vector<std::string> ranges;
    for (std::size_t i = 0; i < indices.size();) {
      std::size_t j = i;
      while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
      ranges.push_back(i == j ? std::to_string(indices[i])
                              : fmt::format("{}-{}", indices[i], indices[j]));
      i = j + 1;
    }
    lines.push_back(fmt::format("{} frame{} {} ({}): {}", key.first, indices.size() == 1 ? "" : "s",
                                fmt::join(ranges, ", "), indices.size(), key.second));
  }
  return lines;
}

std::string DescribeDrive(const Drive& drive) {
  std::string text =
      fmt::format("{} ({}): {} usable scans", drive.name, drive.kind, drive.scans.size());
  if (!drive.scans.empty()) {
    text += fmt::format(" (frames {}..{}, {} .. {})", drive.scans.front().index,
                        drive.scans.back().index, FormatTimestamp(drive.scans.front().stamp_ns),
                        FormatTimestamp(drive.scans.back().stamp_ns));
  }
  for (const auto& c : drive.cameras) {
    text += fmt::format("\n  camera {}: {}x{}, {} usable images", c.model.name, c.model.width,
                        c.model.height, c.frames.size());
  }
  text += fmt::format("\n  map frame: {} ({})", drive.map_frame, drive.map_frame_description);
  if (!drive.skipped.empty()) text += fmt::format("\n  {} frames skipped", drive.skipped.size());
  return text;
}

}  // namespace landmarker
