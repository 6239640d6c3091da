#include "landmarker/sim/simulate.h"

#include "kitti_text.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/core/progress.h"
#include "landmarker/export/coco.h"
#include "landmarker/geo/ins_pose.h"
#include "landmarker/geo/pose.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/sim/ground_truth.h"
#include "landmarker/sim/kitti_calibration.h"
#include "landmarker/sim/scene.h"
#include "landmarker/sim/sensors.h"
#include "landmarker/sim/trajectory.h"
#include "scene_builder.h"

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <vector>

namespace landmarker::sim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kGravity = 9.80665;  // [m/s^2]

double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string FrameName(int i) { return fmt::format("{:010d}", i); }

std::string EncodePng(const cv::Mat& image, int level) {
  std::vector<uchar> buffer;
  if (!cv::imencode(".png", image, buffer, {cv::IMWRITE_PNG_COMPRESSION, level})) {
    throw Error(ErrorKind::kRuntime, "PNG encoding failed");
  }
  return std::string(buffer.begin(), buffer.end());
}

std::string Bytes(const void* data, std::size_t size) {
  return std::string(static_cast<const char*>(data), size);
}

/// The OXTS record of the IMU at time t (seconds on the trajectory clock).
OxtsRecord OxtsAt(const SimScene& scene, const DriveTrajectory& trajectory, double t,
                  const OxtsSimOptions& noise, RandomStream& rng) {
  const Eigen::Isometry3d world_from_imu = trajectory.WorldFromImu(t);
  Eigen::Vector3d position = world_from_imu.translation();
  if (noise.position_noise > 0) {
    position += noise.position_noise * Eigen::Vector3d(rng.Normal(), rng.Normal(), rng.Normal());
  }
  OxtsRecord r;
  r.position = GeodeticFromEnu(scene.origin, position);
  // The INS reports attitude in its own local level (ENU) frame, which is rotated against the
  // scene frame by the meridian convergence; geo's MapFromInsFix gives world_from_level.
  InsFix level_fix;
  level_fix.position = r.position;
  const Eigen::Matrix3d world_from_level =
      MapFromInsFix(scene.origin, level_fix, PoseConvention::kEnu).linear();
  const Eigen::Matrix3d level_from_world = world_from_level.transpose();
  const Eigen::Matrix3d level_from_imu = level_from_world * world_from_imu.linear();
  r.yaw = std::atan2(level_from_imu(1, 0), level_from_imu(0, 0));
  r.pitch = std::asin(std::clamp(-level_from_imu(2, 0), -1.0, 1.0));
  r.roll = std::atan2(level_from_imu(2, 1), level_from_imu(2, 2));
  if (noise.angle_noise > 0) {
    r.roll += noise.angle_noise * rng.Normal();
    r.pitch += noise.angle_noise * rng.Normal();
    r.yaw += noise.angle_noise * rng.Normal();
  }
  // Heading frame: level frame turned by the yaw (the "parallel to earth surface" axes).
  const Eigen::Matrix3d heading_from_level =
      RotationFromRollPitchYaw(0.0, 0.0, r.yaw).transpose();
  const Eigen::Vector3d v_level = level_from_world * trajectory.Velocity(t);
  r.ve = v_level.x();
  r.vn = v_level.y();
  const Eigen::Vector3d v_heading = heading_from_level * v_level;
  r.vf = v_heading.x();
  r.vl = v_heading.y();
  r.vu = v_heading.z();
  // Accelerometers measure specific force: acceleration minus gravity (+g up at rest).
  const Eigen::Vector3d f_world = trajectory.Acceleration(t) + Eigen::Vector3d(0, 0, kGravity);
  r.accel_body = world_from_imu.linear().transpose() * f_world;
  r.accel_level = heading_from_level * (level_from_world * f_world);
  r.rate_body = trajectory.AngularRateBody(t);
  r.rate_level = heading_from_level * (level_from_world * (world_from_imu.linear() * r.rate_body));
  r.pos_accuracy = std::max(0.01, noise.position_noise * std::sqrt(2.0));
  return r;
}

struct PixelStats {
  std::int64_t visible = 0;
  std::int64_t amodal = 0;
  bool touches_border = false;
};

/// Adds one annotation per landmark visible in `view` (exact RLE masks).
int Annotate(const SimScene& scene, const CameraView& view, std::int64_t image_id,
             const Eigen::Vector3d& camera_centre, CocoDataset& coco) {
  std::map<int, PixelStats> stats;
  const int w = view.width, h = view.height;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      const bool border = x == 0 || y == 0 || x == w - 1 || y == h - 1;
      if (view.instance[i] != 0) ++stats[view.instance[i]].visible;
      if (view.amodal[i] != 0) {
        PixelStats& s = stats[view.amodal[i]];
        ++s.amodal;
        s.touches_border = s.touches_border || border;
      }
    }
  }
  std::vector<int> ids;
  for (const auto& [id, s] : stats) {
    if (s.visible > 0) ids.push_back(id);
  }
  std::vector<CocoAnnotation> annotations(ids.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int id = ids[k];
    BinaryMask mask(w, h);
    for (std::size_t i = 0; i < view.instance.size(); ++i) {
      if (view.instance[i] == id) mask.pixels[i] = 1;
    }
    CocoAnnotation& a = annotations[k];
    const SimLandmark* landmark = scene.FindLandmark(id);
    a.image_id = image_id;
    a.category_id = landmark->class_name == "pole" ? 1 : 2;
    SetAnnotationMask(a, mask, MaskFormat::kRle);
    a.landmark_id = id;
    const PixelStats& s = stats.at(id);
    a.visible_fraction = static_cast<double>(s.visible) / static_cast<double>(std::max<std::int64_t>(1, s.amodal));
    a.truncated = s.touches_border;
    a.distance_m = (landmark->base - camera_centre).head<2>().norm();
  }
  for (auto& a : annotations) {
    a.id = static_cast<std::int64_t>(coco.annotations.size()) + 1;
    coco.annotations.push_back(std::move(a));
  }
  return static_cast<int>(ids.size());
}

cv::Mat ColourImage(const CameraView& view) {
  cv::Mat bgr(view.height, view.width, CV_8UC3);
  for (int y = 0; y < view.height; ++y) {
    auto* row = bgr.ptr<std::uint8_t>(y);
    const std::uint8_t* src = view.rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(view.width) * 3;
    for (int x = 0; x < view.width; ++x) {
      row[3 * x + 0] = src[3 * x + 2];
      row[3 * x + 1] = src[3 * x + 1];
      row[3 * x + 2] = src[3 * x + 0];
    }
  }
  return bgr;
}

cv::Mat GreyImage(const CameraView& view) {
  cv::Mat grey(view.height, view.width, CV_8UC1);
  for (int y = 0; y < view.height; ++y) {
    auto* row = grey.ptr<std::uint8_t>(y);
    const std::uint8_t* src = view.rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(view.width) * 3;
    for (int x = 0; x < view.width; ++x) {
      // Integer Rec. 601 luma: identical on every machine.
      row[x] = static_cast<std::uint8_t>((299 * src[3 * x] + 587 * src[3 * x + 1] + 114 * src[3 * x + 2] + 500) / 1000);
    }
  }
  return grey;
}

cv::Mat InstanceImage(const CameraView& view) {
  cv::Mat ids(view.height, view.width, CV_16UC1);
  std::copy(view.instance.begin(), view.instance.end(), ids.ptr<std::uint16_t>(0));
  return ids;
}

Landmark ToLandmark(const SimLandmark& l, const LandmarkGeometry& geometry, int num_points) {
  Landmark out;
  out.id = l.id;
  out.class_name = l.class_name;
  out.subtype = l.subtype;
  out.score = 1.0;
  // The centroid is the point of the main axis at half height (what detectors estimate for a
  // pole-like object; a tree's crown may hang off to one side).
  out.base = geometry.map_from_world * l.base;
  out.centroid = geometry.map_from_world * (l.base + Eigen::Vector3d(0, 0, 0.5 * l.height));
  out.height = l.height;
  out.diameter = l.diameter;
  out.num_points = num_points;
  return out;
}

}  // namespace

SceneOptions ResolveScene(const SimOptions& options) {
  if (options.scene.empty()) return SceneOptions{};
  return LoadSceneOptions(options.scene);
}

SimSummary SimulateDrive(const SimOptions& options, const SceneOptions& scene_options,
                         const fs::path& folder) {
  const auto t_total = Clock::now();
  SimSummary summary;
  const std::int64_t start_ns = ParseUtcTime(options.start_time, "sim.start_time");
  const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / options.frame_rate));
  const std::string date = FormatDateFolder(start_ns);
  const std::string drive_name = fmt::format("{}_drive_{:04d}_sync", date, options.drive_number);
  const fs::path date_folder = folder / date;
  const fs::path drive = date_folder / drive_name;
  summary.drive_folder = drive;
  summary.frames = options.frames;

  // Scene and drive.
  auto t_stage = Clock::now();
  const auto seed = static_cast<std::uint64_t>(options.seed);
  SimScene scene = GenerateScene(scene_options, seed);
  const DriveTrajectory trajectory(scene.street, scene_options.drive, seed);
  summary.times.scene = Since(t_stage);
  summary.landmarks = static_cast<int>(scene.landmarks.size());
  LogInfo("simulate: scene with {} shapes, {} landmarks (seed {})", scene.shapes.size(),
          scene.landmarks.size(), options.seed);

  struct FrameTime {
    std::int64_t start, stamp, end;
  };
  std::vector<FrameTime> times;
  for (int i = 0; i < options.frames; ++i) {
    const std::int64_t s = start_ns + i * period_ns;
    times.push_back({s, s + period_ns / 2, s + period_ns});
  }
  const std::int64_t clock0 = times.front().stamp;  // the trajectory's t = 0
  auto seconds = [&](std::int64_t ns) { return static_cast<double>(ns - clock0) * 1e-9; };
  const double s_last = trajectory.DistanceAt(seconds(times.back().end));
  const double s_first = trajectory.DistanceAt(seconds(times.front().start));
  if (s_last > scene.street.length() - 10.0 || s_first < 0.0) {
    throw ConfigError(fmt::format(
        "sim.frames: {} frames at {} m/s drive from {:.0f} m to {:.0f} m along the street, which "
        "is {} m long (keep 10 m spare); record fewer frames or lengthen street.length / lower "
        "drive.speed in the scene",
        options.frames, scene_options.drive.speed, s_first, s_last, scene.street.length()));
  }

  const SimCalibration calib = MakeSimCalibration(options.cameras.scale, FormatCalibTime(start_ns));
  const Eigen::Isometry3d imu_from_velo = calib.ImuFromVelo();
  const Eigen::Isometry3d velo_from_rect = calib.VeloFromRect();
  WriteFileAtomic(date_folder / "calib_cam_to_cam.txt", calib.cam_to_cam_text);
  WriteFileAtomic(date_folder / "calib_velo_to_cam.txt", calib.velo_to_cam_text);
  WriteFileAtomic(date_folder / "calib_imu_to_velo.txt", calib.imu_to_velo_text);

  // Camera streams: 02/03 colour with ground truth, 00/01 grey on request.
  struct CameraStreamSpec {
    int index;
    bool colour;
    CocoDataset coco;
  };
  std::vector<CameraStreamSpec> cameras;
  if (options.cameras.enabled) {
    if (options.cameras.grey) {
      cameras.push_back({0, false, {}});
      cameras.push_back({1, false, {}});
    }
    cameras.push_back({2, true, {}});
    cameras.push_back({3, true, {}});
  }
  for (auto& cam : cameras) {
    cam.coco.description = fmt::format("landmarker simulated drive {} (seed {}), camera image_{:02d}",
                                       drive_name, options.seed, cam.index);
    cam.coco.image_root = "..";  // file_name is relative to the output folder
    cam.coco.categories = {{1, "pole", "landmark"}, {2, "tree", "landmark"}};
  }

  std::vector<int> landmark_points(scene.landmarks.size() + 1, 0);
  std::vector<std::string> oxts_lines;
  GeoPoint first_fix;
  RandomStream oxts_rng(seed ^ 0x0c75ULL);
  Progress progress("simulate", static_cast<std::uint64_t>(options.frames));
  for (int i = 0; i < options.frames; ++i) {
    ThrowIfCancelled();
    const FrameTime& ft = times[static_cast<std::size_t>(i)];
    const std::string name = FrameName(i);
    std::vector<std::pair<fs::path, std::string>> files;

    // LiDAR sweep.
    t_stage = Clock::now();
    const LidarScan scan =
        SimulateScan(scene, trajectory, imu_from_velo, seconds(ft.start), seconds(ft.end),
                     options.lidar, Mix64(seed) ^ Mix64(0x11da7ULL + static_cast<std::uint64_t>(i)));
    summary.times.lidar += Since(t_stage);
    summary.lidar_points += scan.size();
    summary.lidar_beams += scan.beams;
    for (std::uint32_t label : scan.labels) {
      const std::uint32_t id = label >> 16;
      if (id > 0 && id < landmark_points.size()) ++landmark_points[id];
    }
    files.emplace_back(drive / "velodyne_points" / "data" / (name + ".bin"),
                       Bytes(scan.xyzr.data(), scan.xyzr.size() * sizeof(float)));
    files.emplace_back(drive / "velodyne_points" / "labels" / (name + ".label"),
                       Bytes(scan.labels.data(), scan.labels.size() * sizeof(std::uint32_t)));

    // OXTS at the frame stamp.
    const OxtsRecord record = OxtsAt(scene, trajectory, seconds(ft.stamp), options.oxts, oxts_rng);
    if (i == 0) first_fix = record.position;  // written in shortest round-trip form: exact
    oxts_lines.push_back(FormatOxtsLine(record));
    files.emplace_back(drive / "oxts" / "data" / (name + ".txt"), oxts_lines.back());

    // Cameras, triggered when the LiDAR faces forward.
    std::vector<std::pair<fs::path, cv::Mat>> images;
    const Eigen::Isometry3d world_from_rect =
        trajectory.WorldFromImu(seconds(ft.stamp)) * imu_from_velo * velo_from_rect;
    for (auto& cam : cameras) {
      ThrowIfCancelled();
      const auto& projection = calib.projection[static_cast<std::size_t>(cam.index)];
      t_stage = Clock::now();
      const CameraView view = RenderCamera(scene, world_from_rect, projection, calib.width, calib.height);
      summary.times.cameras += Since(t_stage);
      summary.camera_rays += static_cast<std::size_t>(calib.width) * static_cast<std::size_t>(calib.height);
      const std::string stream = fmt::format("image_{:02d}", cam.index);
      images.emplace_back(drive / stream / "data" / (name + ".png"),
                          cam.colour ? ColourImage(view) : GreyImage(view));
      if (!cam.colour) continue;
      images.emplace_back(folder / "ground_truth" / "instances" / stream / (name + ".png"),
                          InstanceImage(view));
      t_stage = Clock::now();
      CocoImage image;
      image.id = i + 1;
      image.file_name = fmt::format("{}/{}/{}/data/{}.png", date, drive_name, stream, name);
      image.width = calib.width;
      image.height = calib.height;
      image.sequence = drive_name;
      image.frame = i;
      image.camera = stream;
      image.timestamp_ns = ft.stamp;
      cam.coco.images.push_back(image);
      const Eigen::Vector3d centre = world_from_rect * PixelRay(projection, 0, 0).origin;
      summary.annotations += Annotate(scene, view, image.id, centre, cam.coco);
      summary.times.annotations += Since(t_stage);
    }

    // Encode and write (each file atomically; the whole folder is staged by the caller).
    t_stage = Clock::now();
    const int level = options.cameras.png_compression;
    const std::size_t raw_files = files.size();
    files.resize(raw_files + images.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (std::size_t k = 0; k < images.size(); ++k) {
      files[raw_files + k] = {images[k].first, EncodePng(images[k].second, level)};
    }
    for (const auto& [path, content] : files) WriteFileAtomic(path, content);
    summary.times.encode_write += Since(t_stage);
    progress.Add();
  }
  progress.Finish();

  // Timestamps: the sweep is stamped when facing forward, which triggers the cameras.
  t_stage = Clock::now();
  auto stamp_file = [&](const fs::path& path, auto pick) {
    std::string text;
    for (const auto& ft : times) text += FormatKittiTimestamp(pick(ft)) + "\n";
    WriteFileAtomic(path, text);
  };
  stamp_file(drive / "velodyne_points" / "timestamps.txt", [](const FrameTime& f) { return f.stamp; });
  stamp_file(drive / "velodyne_points" / "timestamps_start.txt", [](const FrameTime& f) { return f.start; });
  stamp_file(drive / "velodyne_points" / "timestamps_end.txt", [](const FrameTime& f) { return f.end; });
  stamp_file(drive / "oxts" / "timestamps.txt", [](const FrameTime& f) { return f.stamp; });
  WriteFileAtomic(drive / "oxts" / "dataformat.txt", OxtsDataFormat());
  for (const auto& cam : cameras) {
    stamp_file(drive / fmt::format("image_{:02d}", cam.index) / "timestamps.txt",
               [](const FrameTime& f) { return f.stamp; });
  }

  // Ground truth in the map frame: ENU at the first OXTS fix as written.
  const LandmarkGeometry geometry = LandmarkGeometryInMap(scene, first_fix);
  LandmarkSet observed, all;
  observed.origin = all.origin = first_fix;
  for (const auto& l : scene.landmarks) {
    const int points = landmark_points[static_cast<std::size_t>(l.id)];
    all.landmarks.push_back(ToLandmark(l, geometry, points));
    if (points > 0) observed.landmarks.push_back(all.landmarks.back());
  }
  summary.landmarks_observed = static_cast<int>(observed.landmarks.size());
  const fs::path gt = folder / "ground_truth";
  WriteLandmarksJson(gt / "landmarks.json", observed);
  WriteLandmarksJson(gt / "landmarks_all.json", all);
  WriteFileAtomic(gt / "objects.json", LandmarkGeometryToJson(geometry));
  SceneOptions scene_copy = scene_options;
  WriteFileAtomic(gt / "scene.yaml", SceneOptionsToYaml(scene_copy, /*comments=*/true));
  for (const auto& cam : cameras) {
    if (cam.colour) WriteCoco(gt / fmt::format("coco_image_{:02d}.json", cam.index), cam.coco);
  }
  summary.times.encode_write += Since(t_stage);
  summary.times.total = Since(t_total);
  return summary;
}

}  // namespace landmarker::sim
