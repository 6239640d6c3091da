#include "landmarker/dataset/kitti_raw.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/dataset/calib_file.h"
#include "landmarker/dataset/frame_range.h"
#include "landmarker/dataset/timestamps.h"
#include "landmarker/geo/pose.h"
#include "reader_util.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace landmarker {
namespace fs = std::filesystem;
namespace {

bool IsDriveFolder(const fs::path& p) {
  return fs::is_directory(p / "velodyne_points") || fs::is_directory(p / "oxts") ||
         fs::is_directory(p / "image_00") || fs::is_directory(p / "image_02");
}

// The drive folder from --input (a drive, or a date folder plus dataset.drive).
fs::path ResolveDriveFolder(const fs::path& input, const std::string& drive) {
  if (IsDriveFolder(input)) return input;
  std::vector<fs::path> drives;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(input, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name.find("_drive_") != std::string::npos && IsDriveFolder(e.path())) {
      drives.push_back(e.path());
    }
  }
  std::sort(drives.begin(), drives.end());
  if (!drive.empty()) {
    for (const auto& d : drives) {
      const std::string name = d.filename().string();
      if (name == drive || name.find("_drive_" + drive) != std::string::npos) return d;
    }
    throw InputError(input.string(), fmt::format("no KITTI raw drive '{}' in this folder", drive));
  }
  if (drives.size() == 1) return drives.front();
  if (drives.empty()) {
    throw InputError(input.string(),
                     "not a KITTI raw drive (no velodyne_points/oxts/image_0X folders)");
  }
  std::vector<std::string> names;
  for (const auto& d : drives) names.push_back(d.filename().string());
  throw InputError(input.string(),
                   fmt::format("several drives ({}): choose one with --set dataset.drive=NNNN",
                               fmt::join(names, ", ")));
}

// Timestamps of a stream, or empty when the file is absent. A stream whose clock goes backwards
// is a corrupt file (frames would be matched to the wrong poses), not a frame to skip.
std::vector<std::int64_t> StreamStamps(const fs::path& file) {
  if (!fs::exists(file)) return {};
  auto stamps = ReadTimestampFile(file, TimestampFormat::kDateTime);
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    if (stamps[i] <= stamps[i - 1]) {
      throw InputError(file.string(),
                       fmt::format("line {}: timestamp {} is not after line {} ({})", i + 1,
                                   FormatTimestamp(stamps[i]), i, FormatTimestamp(stamps[i - 1])));
    }
  }
  return stamps;
}

}  // namespace

KittiRawCalibration ReadKittiRawCalibration(const fs::path& date_folder) {
  KittiRawCalibration calib;
  const CalibFile imu = CalibFile::Read(date_folder / "calib_imu_to_velo.txt");
  calib.velo_from_imu = imu.Transform("R", "T");
  const CalibFile velo = CalibFile::Read(date_folder / "calib_velo_to_cam.txt");
  calib.cam0_from_velo = velo.Transform("R", "T");
  const CalibFile cam = CalibFile::Read(date_folder / "calib_cam_to_cam.txt");
  calib.rect00_from_cam0 = cam.Rotation("R_rect_00");
  // Every rectified camera projects through R_rect_00 (the common rectified frame).
  const Eigen::Isometry3d rect00_from_velo =
      MakeIsometry(calib.rect00_from_cam0, Eigen::Vector3d::Zero()) * calib.cam0_from_velo;
  for (int i = 0; i < 4; ++i) {
    const std::string id = fmt::format("{:02d}", i);
    if (!cam.Has("P_rect_" + id)) continue;
    CameraModel model;
    model.name = "image_" + id;
    const auto size = cam.Numbers("S_rect_" + id, 2);
    model.width = static_cast<int>(std::lround(size[0]));
    model.height = static_cast<int>(std::lround(size[1]));
    if (model.width <= 0 || model.height <= 0 || model.width > 100000 || model.height > 100000) {
      throw InputError(cam.path().string(), fmt::format("S_rect_{}: image size {}x{} is not valid",
                                                        id, model.width, model.height));
    }
    Eigen::Vector3d t;
    DecomposeRectifiedProjection(cam.Matrix3x4("P_rect_" + id), model.K, t);
    if (!(model.K(0, 0) > 0.0) || !(model.K(1, 1) > 0.0) || std::abs(model.K(2, 2) - 1.0) > 1e-6) {
      throw InputError(cam.path().string(),
                       fmt::format("P_rect_{}: not a rectified projection K [I | t] (fx, fy > 0, "
                                   "K(2,2) = 1)",
                                   id));
    }
    model.cam_from_lidar = MakeIsometry(Eigen::Matrix3d::Identity(), t) * rect00_from_velo;
    calib.cameras.push_back(model);
  }
  if (calib.cameras.empty()) throw InputError(cam.path().string(), "no P_rect_xx keys");
  return calib;
}

InsFix ParseOxtsLine(const std::string& line, const std::string& file) {
  std::istringstream in(line);
  std::vector<double> v;
  for (std::string token; in >> token && v.size() < 64;) {
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size() || !std::isfinite(x)) {
      throw InputError(file,
                       fmt::format("OXTS value {} is not a number: '{}'", v.size() + 1, token));
    }
    v.push_back(x);
  }
  if (v.size() != 30)
    throw InputError(file, fmt::format("expected 30 OXTS values, got {}", v.size()));
  if (std::abs(v[0]) > 90.0 || std::abs(v[1]) > 180.0) {
    throw InputError(file, fmt::format("latitude/longitude out of range: {} {}", v[0], v[1]));
  }
  // Garbage that parses as numbers would otherwise become infinite or NaN poses downstream.
  if (std::abs(v[2]) > 1e5) throw InputError(file, fmt::format("altitude out of range: {} m", v[2]));
  for (int k = 3; k < 6; ++k) {
    if (std::abs(v[k]) > 4.0 * M_PI) {
      throw InputError(file, fmt::format("OXTS value {} (roll/pitch/yaw) out of range: {} rad",
                                         k + 1, v[k]));
    }
  }
  InsFix fix;
  fix.position = {v[0], v[1], v[2]};
  fix.roll = v[3];
  fix.pitch = v[4];
  fix.yaw = v[5];
  return fix;
}

// A function-try-block: every std::filesystem error met on the way becomes an InputError.
Drive OpenKittiRaw(const fs::path& input, const DatasetOptions& dataset,
                   const PoseOptions& poses) try {
  const fs::path folder = ResolveDriveFolder(input, dataset.drive);
  const fs::path date_folder = folder.parent_path();
  const FrameRange range = ParseFrameRange(dataset.frames, "dataset.frames");
  const KittiRawCalibration calib = ReadKittiRawCalibration(date_folder);

  Drive drive;
  drive.kind = "kitti_raw";
  drive.name = folder.filename().string();
  drive.root = folder;
  drive.source = input;
  drive.body_frame = "imu";
  drive.body_from_lidar = calib.velo_from_imu.inverse();
  drive.lidar.name = "velodyne_points";
  drive.lidar.read.format = "bin";
  drive.lidar.point_time = detail::ResolvePointTime(dataset.point_time, PointTimeSource::kAzimuth);
  drive.lidar.rotation = ParseLidarRotation(dataset.lidar_rotation);
  auto& skipped = drive.skipped;

  // --- OXTS -> trajectory of the IMU -------------------------------------------------------
  const auto oxts_stamps = StreamStamps(folder / "oxts" / "timestamps.txt");
  const auto oxts_files = detail::ListNumberedFiles(folder / "oxts" / "data", ".txt");
  if (oxts_stamps.empty())
    throw InputError((folder / "oxts" / "timestamps.txt").string(), "missing or empty");
  std::map<int, InsFix> fixes;
  for (const auto& [index, path] : oxts_files) {
    if (index >= static_cast<int>(oxts_stamps.size())) {
      skipped.push_back({"oxts", index, "no line in oxts/timestamps.txt"});
      continue;
    }
    std::string text = ReadFileToString(path);
    fixes.emplace(index, ParseOxtsLine(text, path.string()));
  }
  const PoseConvention convention = ParsePoseConvention(poses.convention);
  if (poses.origin.size() == 3) {
    drive.origin = GeoPoint{poses.origin[0], poses.origin[1], poses.origin[2]};
  } else {
    for (const auto& [index, fix] : fixes) {
      if (range.Contains(index)) {
        drive.origin = fix.position;
        break;
      }
    }
    if (!drive.origin && !fixes.empty()) drive.origin = fixes.begin()->second.position;
  }
  drive.trajectory.set_limits(poses.limits());
  std::int64_t last_stamp = std::numeric_limits<std::int64_t>::min();
  for (const auto& [index, fix] : fixes) {
    const std::int64_t t = oxts_stamps[static_cast<std::size_t>(index)];
    if (t <= last_stamp) {
      skipped.push_back({"oxts", index, "timestamp not after the previous OXTS sample"});
      continue;
    }
    drive.trajectory.Add(t, MapFromInsFix(*drive.origin, fix, convention));
    last_stamp = t;
  }
  drive.map_frame = convention == PoseConvention::kEnu ? "enu" : "kitti_mercator";
  if (drive.origin) {
    drive.map_frame_description =
        fmt::format("{} at lat {:.9f} lon {:.9f} alt {:.3f} (x east, y north, z up)",
                    convention == PoseConvention::kEnu ? "WGS84 tangent plane (ENU)"
                                                       : "KITTI spherical Mercator",
                    drive.origin->latitude, drive.origin->longitude, drive.origin->altitude);
  }

  // --- velodyne scans ------------------------------------------------------------------------
  const fs::path velo = folder / "velodyne_points";
  const auto stamps = StreamStamps(velo / "timestamps.txt");
  auto starts = StreamStamps(velo / "timestamps_start.txt");
  auto ends = StreamStamps(velo / "timestamps_end.txt");
  const auto scan_files = detail::ListNumberedFiles(velo / "data", ".bin");
  const auto label_files =
      detail::ListNumberedFiles(velo / "labels", ".label");  // simulator ground truth
  const bool sweep_stamps = starts.size() == stamps.size() && ends.size() == stamps.size();
  if (!stamps.empty() && !sweep_stamps) {
    LogWarn(
        "{}: no complete timestamps_start/_end.txt: assuming {:.0f} ms sweeps centred on the "
        "stamps",
        velo.string(), dataset.sweep_period * 1e3);
  }
  const auto half_sweep = static_cast<std::int64_t>(std::llround(dataset.sweep_period * 0.5e9));
  for (const auto& [index, path] : scan_files) {
    if (!range.Contains(index)) continue;
    if (index >= static_cast<int>(stamps.size())) {
      skipped.push_back({drive.lidar.name, index, "no line in velodyne_points/timestamps.txt"});
      continue;
    }
    ScanFrame frame;
    frame.index = index;
    frame.path = path;
    frame.stamp_ns = stamps[static_cast<std::size_t>(index)];
    frame.start_ns =
        sweep_stamps ? starts[static_cast<std::size_t>(index)] : frame.stamp_ns - half_sweep;
    frame.end_ns =
        sweep_stamps ? ends[static_cast<std::size_t>(index)] : frame.stamp_ns + half_sweep;
    if (frame.end_ns < frame.start_ns || frame.stamp_ns < frame.start_ns ||
        frame.stamp_ns > frame.end_ns) {
      skipped.push_back({drive.lidar.name, index, "sweep start/stamp/end not in order"});
      continue;
    }
    if (!fixes.count(index)) {
      skipped.push_back({drive.lidar.name, index, "no OXTS file in oxts/data"});
      continue;
    }
    if (const auto it = label_files.find(index); it != label_files.end())
      frame.label_path = it->second;
    if (!detail::SweepHasPoses(drive.trajectory, frame, drive.lidar.name, skipped)) continue;
    drive.scans.push_back(frame);
  }
  // Frames with a timestamp but no scan file.
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    const int index = static_cast<int>(i);
    if (range.Contains(index) && !scan_files.count(index)) {
      skipped.push_back({drive.lidar.name, index, "no scan file in velodyne_points/data"});
    }
  }

  // --- cameras -------------------------------------------------------------------------------
  for (const auto& model : calib.cameras) {
    const fs::path stream = folder / model.name;
    if (!fs::is_directory(stream)) continue;
    CameraStream camera;
    camera.model = model;
    const auto image_stamps = StreamStamps(stream / "timestamps.txt");
    const auto files = detail::ListNumberedFiles(stream / "data", ".png");
    for (std::size_t i = 0; i < image_stamps.size(); ++i) {
      const int index = static_cast<int>(i);
      if (!range.Contains(index)) continue;
      const auto it = files.find(index);
      if (it == files.end()) {
        skipped.push_back({model.name, index, fmt::format("no image file in {}/data", model.name)});
      } else if (!fixes.count(index)) {
        skipped.push_back({model.name, index, "no OXTS file in oxts/data"});
      } else {
        camera.frames.push_back({index, it->second, image_stamps[i]});
      }
    }
    for (const auto& [index, path] : files) {
      if (range.Contains(index) && index >= static_cast<int>(image_stamps.size())) {
        skipped.push_back(
            {model.name, index, fmt::format("no line in {}/timestamps.txt", model.name)});
      }
    }
    if (dataset.check_image_size) {
      detail::CheckImageSizes(camera, (date_folder / "calib_cam_to_cam.txt").string() + " S_rect_" +
                                          model.name.substr(6));
    }
    detail::DropImagesWithoutPose(drive.trajectory, camera, skipped);
    drive.cameras.push_back(std::move(camera));
  }
  return drive;
} catch (const fs::filesystem_error& e) {
  throw detail::UnreadablePath(input, e);
}

}  // namespace landmarker
