// A short simulated drive checked through its written files: layout and timestamps agree across
// streams, labelled LiDAR points lie on their landmark's exact surface once each point gets the
// pose of its own firing time, ground-truth surface points project into their masks with the
// written calibration and OXTS, COCO masks equal the instance images, the KITTI reader opens
// the drive unchanged, and the output is byte-identical for the same seed.
#include "landmarker/core/error.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/dataset/kitti_raw.h"
#include "landmarker/export/coco.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/sim/ground_truth.h"
#include "landmarker/sim/scene.h"
#include "landmarker/sim/simulate.h"
#include "test_support.h"
#include "written_drive.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace landmarker::sim {
namespace {

namespace fs = std::filesystem;
using namespace test_files;

constexpr int kFrames = 4;

SimOptions ExactOptions() {
  SimOptions o;
  o.seed = 3;
  o.frames = kFrames;
  o.lidar.azimuth_steps = 1500;
  o.lidar.range_noise = 0;
  o.lidar.dropout = 0;
  o.lidar.outlier_rate = 0;
  o.lidar.reflectance_noise = 0;
  o.lidar.foliage_depth = 0;  // crown returns on the crown's surface
  o.cameras.scale = 0.5;
  return o;
}

SceneOptions TestScene() {
  SceneOptions s;
  s.street.length = 160;
  return s;
}

std::string Name(int i, const char* ext) {
  char name[32];
  std::snprintf(name, sizeof(name), "%010d%s", i, ext);
  return name;
}

class SimDrive : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(test::ScratchDir() / "drive");
    summary_ = new SimSummary(SimulateDrive(ExactOptions(), TestScene(), *root_));
  }
  static void TearDownTestSuite() {
    delete root_;
    delete summary_;
  }
  static const fs::path& root() { return *root_; }
  static const fs::path& drive() { return summary_->drive_folder; }
  static fs::path date() { return drive().parent_path(); }

  static fs::path* root_;
  static SimSummary* summary_;
};
fs::path* SimDrive::root_ = nullptr;
SimSummary* SimDrive::summary_ = nullptr;

TEST_F(SimDrive, LayoutAndTimestampsAreConsistentAcrossStreams) {
  EXPECT_EQ(drive().filename().string(), date().filename().string() + "_drive_0001_sync");
  for (const char* f : {"calib_cam_to_cam.txt", "calib_velo_to_cam.txt", "calib_imu_to_velo.txt"}) {
    EXPECT_THAT(ReadFileToString(date() / f), ::testing::StartsWith("calib_time: ")) << f;
  }
  const auto start = ReadStamps(drive() / "velodyne_points" / "timestamps_start.txt");
  const auto stamp = ReadStamps(drive() / "velodyne_points" / "timestamps.txt");
  const auto end = ReadStamps(drive() / "velodyne_points" / "timestamps_end.txt");
  ASSERT_EQ(start.size(), static_cast<std::size_t>(kFrames));
  ASSERT_EQ(stamp.size(), start.size());
  ASSERT_EQ(end.size(), start.size());
  for (int i = 0; i < kFrames; ++i) {
    EXPECT_LT(start[i], stamp[i]);
    EXPECT_EQ(stamp[i] - start[i], end[i] - stamp[i]);  // forward at half sweep
    if (i + 1 < kFrames) {
      EXPECT_EQ(end[i], start[i + 1]);
    }
  }
  for (const char* stream : {"oxts", "image_02", "image_03"}) {
    EXPECT_EQ(ReadStamps(drive() / stream / "timestamps.txt"), stamp) << stream;
  }
  // The same dataformat.txt as the real drive (compared only where the real data is present).
  const fs::path real_format = test::DataPath("kitti_raw/2011_09_26/2011_09_26_drive_0001_sync/oxts/dataformat.txt");
  if (fs::exists(real_format)) {
    EXPECT_EQ(ReadFileToString(drive() / "oxts" / "dataformat.txt"), ReadFileToString(real_format));
  } else {
    EXPECT_FALSE(ReadFileToString(drive() / "oxts" / "dataformat.txt").empty());
  }
  const auto calib = ReadCalibration(date());
  for (int i = 0; i < kFrames; ++i) {
    EXPECT_TRUE(fs::exists(drive() / "velodyne_points" / "data" / Name(i, ".bin")));
    EXPECT_TRUE(fs::exists(drive() / "velodyne_points" / "labels" / Name(i, ".label")));
    EXPECT_TRUE(fs::exists(drive() / "oxts" / "data" / Name(i, ".txt")));
    for (const char* cam : {"image_02", "image_03"}) {
      const cv::Mat image = cv::imread((drive() / cam / "data" / Name(i, ".png")).string(), cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(image.empty());
      EXPECT_EQ(image.type(), CV_8UC3);
      EXPECT_EQ(image.cols, calib.width);
      EXPECT_EQ(image.rows, calib.height);
      const cv::Mat ids = cv::imread((root() / "ground_truth" / "instances" / cam / Name(i, ".png")).string(),
                                     cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(ids.empty());
      EXPECT_EQ(ids.type(), CV_16UC1);
      EXPECT_EQ(ids.size(), image.size());
    }
  }
  EXPECT_EQ(calib.width, 621);
  EXPECT_EQ(calib.height, 188);
  EXPECT_FALSE(fs::exists(drive() / "image_00")) << "grey cameras are off by default";
}

// The labelled landmark points of a written drive, each put in the world with the pose of its
// own firing time (deskewed) and with the frame's pose (raw).
struct LandmarkPoint {
  std::uint32_t id = 0, cls = 0;
  Eigen::Vector3d world, world_raw;
  Eigen::Vector3d sensor;  ///< the LiDAR's centre at the point's firing time
};

std::vector<LandmarkPoint> LandmarkPointsOf(const fs::path& drive, int frames,
                                            GeoPoint* origin = nullptr) {
  const auto calib = ReadCalibration(drive.parent_path());
  GeoPoint first_fix;
  const auto poses = ReadOxtsPoses(drive, frames, &first_fix);
  if (origin) *origin = first_fix;
  const auto start = ReadStamps(drive / "velodyne_points" / "timestamps_start.txt");
  const auto stamp = ReadStamps(drive / "velodyne_points" / "timestamps.txt");
  const auto end = ReadStamps(drive / "velodyne_points" / "timestamps_end.txt");
  const Eigen::Affine3d imu_from_velo = calib.velo_from_imu.inverse();
  std::vector<LandmarkPoint> out;
  for (int i = 0; i < frames; ++i) {
    const auto xyzr = ReadBinary<float>(drive / "velodyne_points" / "data" / Name(i, ".bin"));
    const auto labels =
        ReadBinary<std::uint32_t>(drive / "velodyne_points" / "labels" / Name(i, ".label"));
    EXPECT_EQ(xyzr.size(), 4 * labels.size());
    for (std::size_t k = 0; k < labels.size() && 4 * k + 2 < xyzr.size(); ++k) {
      if ((labels[k] >> 16) == 0) continue;
      const Eigen::Vector3d p(xyzr[4 * k], xyzr[4 * k + 1], xyzr[4 * k + 2]);
      // Clockwise sweep from the back (seen from above): fraction = (pi - azimuth) / (2 pi).
      const double f = (M_PI - std::atan2(p.y(), p.x())) / (2 * M_PI);
      const auto t = start[i] + static_cast<std::int64_t>(std::llround(f * static_cast<double>(end[i] - start[i])));
      const Eigen::Affine3d map_from_velo = PoseAt(poses, stamp, t) * imu_from_velo;
      out.push_back({labels[k] >> 16, labels[k] & 0xffff, map_from_velo * p,
                     poses[static_cast<std::size_t>(i)] * (imu_from_velo * p),
                     map_from_velo.translation()});
    }
  }
  return out;
}

TEST_F(SimDrive, LabelledPointsLieOnTheirLandmarkWhenDeskewed) {
  const LandmarkGeometry geometry = ReadLandmarkGeometry(root() / "ground_truth" / "objects.json");
  GeoPoint origin;
  const std::vector<LandmarkPoint> points = LandmarkPointsOf(drive(), kFrames, &origin);
  EXPECT_NEAR(geometry.origin.latitude, origin.latitude, 1e-12);
  double sum_sq = 0, sum_sq_raw = 0, worst = 0;
  const std::set<std::uint32_t> landmark_classes = {71, 70, 80, 81};
  for (const LandmarkPoint& p : points) {
    EXPECT_TRUE(landmark_classes.count(p.cls)) << "class " << p.cls;
    const double d = DistanceToLandmarkSurface(geometry, static_cast<int>(p.id), p.world);
    const double d_raw = DistanceToLandmarkSurface(geometry, static_cast<int>(p.id), p.world_raw);
    sum_sq += d * d;
    sum_sq_raw += d_raw * d_raw;
    worst = std::max(worst, d);
  }
  const std::size_t labelled = points.size();
  ASSERT_GT(labelled, 2000u);
  const double rms = std::sqrt(sum_sq / labelled), rms_raw = std::sqrt(sum_sq_raw / labelled);
  // Float32 storage and interpolating 10 Hz poses leave well under a millimetre.
  EXPECT_LT(rms, 0.001);
  EXPECT_LT(worst, 0.005);
  // Without per-point poses the car's motion during the sweep smears the landmarks.
  EXPECT_GT(rms_raw, 20 * rms);
  EXPECT_GT(rms_raw, 0.05);
}

TEST(SimDriveRuns, BeamsEnterFoliageButStopAtWood) {
  SimOptions o = ExactOptions();
  o.frames = kFrames;
  o.cameras.enabled = false;
  o.lidar.azimuth_steps = 4000;
  o.lidar.foliage_depth = 0.5;
  const fs::path base = test::ScratchDir();
  const SimSummary s = SimulateDrive(o, TestScene(), base);
  const LandmarkGeometry geometry = ReadDriveGroundTruth(base).geometry;
  // The depth along the beam: from where the beam first meets anything (the regenerated scene,
  // in its world frame) to the return.
  const SimScene scene = GenerateScene(TestScene(), o.seed);
  const Eigen::Isometry3d world_from_map = geometry.map_from_world.inverse();
  std::vector<double> crown_depths;
  double worst_outside = 0, worst_wood = 0, shallowest = 0;
  for (const LandmarkPoint& p : LandmarkPointsOf(s.drive_folder, o.frames)) {
    const double d = SignedDistanceToLandmark(geometry, static_cast<int>(p.id), p.world);
    if (p.cls == semantic::kVegetation) {
      Ray ray;
      ray.origin = world_from_map * p.sensor;
      const Eigen::Vector3d to_point = world_from_map * p.world - ray.origin;
      ray.direction = to_point.normalized();
      const RayHit first = scene.Cast(ray, 0.0, to_point.norm() + 1.0);
      ASSERT_TRUE(first.hit());
      crown_depths.push_back(to_point.norm() - first.t);
      shallowest = std::min(shallowest, crown_depths.back());
      worst_outside = std::max(worst_outside, d);
    } else {
      // Wood inside a crown is inside the landmark's union: measure it to the wooden parts.
      double to_wood = std::numeric_limits<double>::infinity();
      for (const GroundTruthPart& part : geometry.Find(static_cast<int>(p.id))->parts) {
        if (part.role != "crown") {
          to_wood = std::min(to_wood, std::abs(SignedDistance(part.shape, p.world)));
        }
      }
      worst_wood = std::max(worst_wood, to_wood);
    }
  }
  ASSERT_GT(crown_depths.size(), 150u);
  // Crown returns lie inside the crown (none outside it), behind where their beam entered it;
  // trunks, branches and poles stay exact surfaces.
  EXPECT_LT(worst_outside, 0.005);
  EXPECT_GT(shallowest, -0.005);
  EXPECT_LT(worst_wood, 0.005);
  // Exponential depths (mean 0.5 m, median 0.35 m), cut short where crowns are thinner.
  std::sort(crown_depths.begin(), crown_depths.end());
  const double median = crown_depths[crown_depths.size() / 2];
  EXPECT_GT(median, 0.1);
  EXPECT_LT(median, 0.4);
  EXPECT_GT(crown_depths[crown_depths.size() * 9 / 10], 0.5);
}

// Points on a part's surface (a grid over its parameters).
std::vector<Eigen::Vector3d> SurfaceSamples(const Shape& s, int n) {
  std::vector<Eigen::Vector3d> out;
  switch (s.type) {
    case ShapeType::kCylinder: {
      const Eigen::Vector3d axis = (s.p1 - s.p0).normalized();
      const Eigen::Vector3d b1 = axis.cross(std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX()).normalized();
      const Eigen::Vector3d b2 = axis.cross(b1);
      for (int i = 0; i < n; ++i) {
        for (int j = 1; j < 4 * n; ++j) {
          const double a = 2 * M_PI * i / n, h = static_cast<double>(j) / (4 * n);
          out.push_back(s.p0 + h * (s.p1 - s.p0) + s.extent.x() * (std::cos(a) * b1 + std::sin(a) * b2));
        }
      }
      break;
    }
    case ShapeType::kBox:
      for (int face = 0; face < 6; ++face) {
        const int axis = face / 2;
        for (int i = 1; i < n; ++i) {
          for (int j = 1; j < n; ++j) {
            Eigen::Vector3d local;
            local[axis] = (face % 2 ? 1 : -1) * s.extent[axis];
            local[(axis + 1) % 3] = (2.0 * i / n - 1) * s.extent[(axis + 1) % 3];
            local[(axis + 2) % 3] = (2.0 * j / n - 1) * s.extent[(axis + 2) % 3];
            out.push_back(s.p0 + s.rotation * local);
          }
        }
      }
      break;
    case ShapeType::kEllipsoid:
      for (int i = 1; i < n; ++i) {
        for (int j = 0; j < 2 * n; ++j) {
          const double th = M_PI * i / n, ph = M_PI * j / n;
          const Eigen::Vector3d local(s.extent.x() * std::sin(th) * std::cos(ph),
                                      s.extent.y() * std::sin(th) * std::sin(ph), s.extent.z() * std::cos(th));
          out.push_back(s.p0 + s.rotation * local);
        }
      }
      break;
    case ShapeType::kTriangle: break;
  }
  return out;
}

TEST_F(SimDrive, GroundTruthSurfacePointsProjectIntoTheirMasks) {
  const auto calib = ReadCalibration(date());
  GeoPoint origin;
  const auto poses = ReadOxtsPoses(drive(), kFrames, &origin);
  const LandmarkGeometry geometry = ReadLandmarkGeometry(root() / "ground_truth" / "objects.json");
  // Visibility needs a ray caster: the regenerated scene (in its world frame).
  const SimScene scene = GenerateScene(TestScene(), ExactOptions().seed);
  const Eigen::Isometry3d world_from_map = geometry.map_from_world.inverse();
  std::size_t tested = 0, exact = 0, near = 0;
  for (int i : {0, kFrames - 1}) {
    for (int cam : {2, 3}) {
      const cv::Mat ids = cv::imread((root() / "ground_truth" / "instances" / ("image_0" + std::to_string(cam)) /
                                      Name(i, ".png")).string(), cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(ids.empty());
      const Eigen::Matrix<double, 3, 4>& P = calib.projection[cam];
      // rect_from_map = R_rect_00 * cam0_from_velo * velo_from_imu * imu_from_map.
      Eigen::Affine3d rect_from_cam0 = Eigen::Affine3d::Identity();
      rect_from_cam0.linear() = calib.rect00;
      const Eigen::Affine3d rect_from_map =
          rect_from_cam0 * calib.cam0_from_velo * calib.velo_from_imu * Eigen::Affine3d(poses[static_cast<std::size_t>(i)].inverse());
      // The camera centre: P [C; 1] = 0.
      const Eigen::Vector3d centre_rect = -P.leftCols<3>().inverse() * P.col(3);
      const Eigen::Vector3d centre_world = world_from_map * (rect_from_map.inverse() * centre_rect);
      for (const auto& l : geometry.landmarks) {
        for (const auto& part : l.parts) {
          for (const Eigen::Vector3d& p_map : SurfaceSamples(part.shape, 10)) {
            const Eigen::Vector3d x = rect_from_map * p_map;
            const Eigen::Vector3d uvw = P * x.homogeneous();
            if (uvw.z() < 0.5) continue;
            const double u = uvw.x() / uvw.z(), v = uvw.y() / uvw.z();
            const int col = static_cast<int>(std::lround(u)), row = static_cast<int>(std::lround(v));
            if (col < 1 || row < 1 || col >= ids.cols - 1 || row >= ids.rows - 1) continue;
            const Eigen::Vector3d p_world = world_from_map * p_map;
            Ray ray;
            ray.origin = centre_world;
            ray.direction = (p_world - centre_world).normalized();
            const double dist = (p_world - centre_world).norm();
            const RayHit hit = scene.Cast(ray, 0.05, dist + 1.0);
            if (!hit.hit() || std::abs(hit.t - dist) > 1e-4) continue;  // occluded
            // Only points well inside their landmark's silhouette: the rays one pixel to each
            // side (through the written P) meet the same landmark. Sub-pixel poles far away
            // are legitimately missed by every pixel centre.
            bool interior = true;
            for (const auto& [du, dv] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}) {
              const Eigen::Vector3d dir_rect = P.leftCols<3>().inverse() * Eigen::Vector3d(u + du, v + dv, 1.0);
              Ray side;
              side.origin = centre_world;
              side.direction = (world_from_map.linear() * (rect_from_map.linear().inverse() * dir_rect)).normalized();
              const RayHit h = scene.Cast(side, 0.05, 1e4);
              interior = interior && h.hit() && scene.SurfaceOf(h.shape).landmark == l.id;
            }
            if (!interior) continue;
            ++tested;
            if (ids.at<std::uint16_t>(row, col) == l.id) ++exact;
            bool found = false;
            for (int dr = -1; dr <= 1 && !found; ++dr) {
              for (int dc = -1; dc <= 1 && !found; ++dc) found = ids.at<std::uint16_t>(row + dr, col + dc) == l.id;
            }
            near += found;
          }
        }
      }
    }
  }
  ASSERT_GT(tested, 1000u);
  // Thin branches and weeds at the feet put many sub-pixel edges into the half-size images,
  // where the rounded pixel may show what lies beside the sample: at most 1 %.
  EXPECT_GT(static_cast<double>(exact) / tested, 0.99) << exact << " of " << tested;
  EXPECT_GT(static_cast<double>(near) / tested, 0.9999) << near << " of " << tested;
}

TEST_F(SimDrive, CocoMasksEqualTheInstanceImages) {
  const CocoDataset coco = ReadCoco(root() / "ground_truth" / "coco_image_02.json");
  ASSERT_EQ(coco.images.size(), static_cast<std::size_t>(kFrames));
  ASSERT_EQ(coco.categories.size(), 2u);
  EXPECT_EQ(coco.categories[0].name, "pole");
  EXPECT_EQ(coco.categories[1].name, "tree");
  const LandmarkSet all = ReadLandmarksJson(root() / "ground_truth" / "landmarks_all.json");
  std::map<int, std::string> class_of;
  for (const auto& l : all.landmarks) class_of[l.id] = l.class_name;
  std::map<std::int64_t, int> per_image;
  for (const auto& a : coco.annotations) ++per_image[a.image_id];
  for (const auto& image : coco.images) {
    EXPECT_TRUE(fs::exists(root() / image.file_name)) << image.file_name;
    const cv::Mat ids = cv::imread((root() / "ground_truth" / "instances" / "image_02" / Name(image.frame, ".png")).string(),
                                   cv::IMREAD_UNCHANGED);
    std::set<int> present;
    for (int r = 0; r < ids.rows; ++r) {
      for (int c = 0; c < ids.cols; ++c) {
        if (ids.at<std::uint16_t>(r, c)) present.insert(ids.at<std::uint16_t>(r, c));
      }
    }
    EXPECT_EQ(per_image[image.id], static_cast<int>(present.size()));
    for (const auto& a : coco.annotations) {
      if (a.image_id != image.id) continue;
      EXPECT_TRUE(present.count(a.landmark_id));
      EXPECT_EQ(coco.categories[static_cast<std::size_t>(a.category_id - 1)].name, class_of.at(a.landmark_id));
      const BinaryMask mask = AnnotationMask(a, image.width, image.height);
      std::int64_t area = 0;
      for (int r = 0; r < ids.rows; ++r) {
        for (int c = 0; c < ids.cols; ++c) {
          const bool in = ids.at<std::uint16_t>(r, c) == a.landmark_id;
          ASSERT_EQ(mask.at(c, r) != 0, in);
          area += in;
        }
      }
      EXPECT_EQ(a.area, area);
      const PixelBox box = mask.Box();
      EXPECT_EQ(a.bbox.x, box.x);
      EXPECT_EQ(a.bbox.w, box.w);
      EXPECT_GT(a.visible_fraction, 0.0);
      EXPECT_LE(a.visible_fraction, 1.0);
    }
  }
  EXPECT_GT(coco.annotations.size(), 10u);
}

TEST_F(SimDrive, GroundTruthListsObservedLandmarksInTheMapFrame) {
  const DriveGroundTruth gt = ReadDriveGroundTruth(root());
  ASSERT_TRUE(gt.observed.origin.has_value());
  EXPECT_EQ(gt.observed.frame, "map");
  EXPECT_GT(gt.all.landmarks.size(), gt.observed.landmarks.size());
  ASSERT_GT(gt.observed.landmarks.size(), 5u);
  std::map<int, int> counted;
  for (int i = 0; i < kFrames; ++i) {
    for (std::uint32_t label : ReadBinary<std::uint32_t>(drive() / "velodyne_points" / "labels" / Name(i, ".label"))) {
      if (label >> 16) ++counted[static_cast<int>(label >> 16)];
    }
  }
  for (const auto& l : gt.observed.landmarks) {
    EXPECT_EQ(l.num_points, counted[l.id]) << l.id;
    const GroundTruthLandmark* g = gt.geometry.Find(l.id);
    ASSERT_NE(g, nullptr);
    EXPECT_NEAR((g->base - l.base).norm(), 0.0, 1e-9);
    // The base is on the shaft/trunk axis at the ground, the centroid above it.
    EXPECT_NEAR(SignedDistanceToLandmark(gt.geometry, l.id, l.base + Eigen::Vector3d(0, 0, 0.3)), -0.5 * l.diameter, 1e-3);
    EXPECT_NEAR((l.centroid - l.base).head<2>().norm(), 0.0, 1e-3);
    EXPECT_NEAR(l.centroid.z() - l.base.z(), 0.5 * l.height, 1e-3);
  }
  // Frame 0's IMU is the map origin.
  EXPECT_NEAR(gt.observed.origin->latitude, gt.geometry.origin.latitude, 0.0);
}

TEST_F(SimDrive, KittiReaderOpensTheDriveUnchanged) {
  const Drive d = OpenDrive(drive());
  EXPECT_EQ(d.kind, "kitti_raw");
  ASSERT_EQ(d.scans.size(), static_cast<std::size_t>(kFrames));
  EXPECT_TRUE(d.skipped.empty());
  ASSERT_NE(d.FindCamera("image_02"), nullptr);
  EXPECT_EQ(d.FindCamera("image_02")->frames.size(), static_cast<std::size_t>(kFrames));
  // Deskewed through the reader's own trajectory, labelled points sit on their landmarks.
  const LandmarkGeometry geometry = ReadLandmarkGeometry(root() / "ground_truth" / "objects.json");
  double worst = 0;
  std::size_t n = 0;
  for (const auto& frame : d.scans) {
    const PointCloud scan = LoadScan(d, frame);
    ASSERT_TRUE(scan.has_time());
    // Labels through the reader when it attaches them, else straight from the label file.
    std::vector<std::uint32_t> labels = scan.label;
    if (labels.empty()) {
      labels = ReadBinary<std::uint32_t>(drive() / "velodyne_points" / "labels" / Name(frame.index, ".label"));
    }
    ASSERT_EQ(labels.size(), scan.size());
    for (std::size_t k = 0; k < scan.size(); ++k) {
      const int id = static_cast<int>(labels[k] >> 16);
      if (id == 0) continue;
      const auto t = frame.stamp_ns + static_cast<std::int64_t>(std::llround(scan.time[k] * 1e9));
      const auto pose = MapFromLidarAt(d, t);
      if (!pose) continue;
      const Eigen::Vector3d q = *pose * (scan.origin + scan.points[k].cast<double>());
      worst = std::max(worst, DistanceToLandmarkSurface(geometry, id, q));
      ++n;
    }
  }
  EXPECT_GT(n, 1000u);
  EXPECT_LT(worst, 0.01);
}

TEST(SimDriveRuns, SameSeedIsByteIdenticalOtherSeedDiffers) {
  SimOptions o = ExactOptions();
  o.frames = 2;
  o.lidar = LidarSimOptions{};  // with noise, so that the noise is covered too
  o.lidar.azimuth_steps = 500;
  o.cameras.scale = 0.25;
  const fs::path base = test::ScratchDir();
  SimulateDrive(o, TestScene(), base / "a");
  SimulateDrive(o, TestScene(), base / "b");
  o.seed = 4;
  SimulateDrive(o, TestScene(), base / "c");
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(base / "a")) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), base / "a");
    ASSERT_TRUE(fs::exists(base / "b" / rel)) << rel;
    EXPECT_EQ(ReadFileToString(entry.path()), ReadFileToString(base / "b" / rel)) << rel;
    ++files;
  }
  EXPECT_GT(files, 20u);
  EXPECT_NE(ReadFileToString(base / "a" / "ground_truth" / "landmarks_all.json"),
            ReadFileToString(base / "c" / "ground_truth" / "landmarks_all.json"));
}

TEST(SimDriveRuns, NoisyScanHasNoiseOutliersAndDropouts) {
  SimOptions o = ExactOptions();
  o.frames = 1;
  o.lidar = LidarSimOptions{};
  o.lidar.azimuth_steps = 2000;
  o.lidar.outlier_rate = 0.002;
  o.lidar.foliage_depth = 0;  // only the range noise moves points off the surface
  o.cameras.enabled = false;
  const fs::path base = test::ScratchDir();
  const SimSummary s = SimulateDrive(o, TestScene(), base);
  EXPECT_FALSE(fs::exists(s.drive_folder / "image_02"));
  const auto labels = ReadBinary<std::uint32_t>(s.drive_folder / "velodyne_points" / "labels" / Name(0, ".label"));
  std::size_t outliers = 0;
  for (auto l : labels) outliers += (l & 0xffff) == 99;
  EXPECT_GT(outliers, 50u);
  EXPECT_LT(s.lidar_points, s.lidar_beams);
  // Range noise: labelled points scatter about the surface with roughly the configured sigma.
  const DriveGroundTruth gt = ReadDriveGroundTruth(base);
  const auto xyzr = ReadBinary<float>(s.drive_folder / "velodyne_points" / "data" / Name(0, ".bin"));
  GeoPoint origin;
  const auto poses = ReadOxtsPoses(s.drive_folder, 1, &origin);
  const auto calib = ReadCalibration(s.drive_folder.parent_path());
  double sum_sq = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < labels.size(); ++k) {
    if ((labels[k] >> 16) == 0) continue;
    const Eigen::Vector3d p(xyzr[4 * k], xyzr[4 * k + 1], xyzr[4 * k + 2]);
    // Only points near the forward direction: their firing time is the stamp.
    if (std::abs(std::atan2(p.y(), p.x())) > 0.05) continue;
    const Eigen::Vector3d q = poses[0] * (calib.velo_from_imu.inverse() * p);
    const double d = SignedDistanceToLandmark(gt.geometry, static_cast<int>(labels[k] >> 16), q);
    sum_sq += d * d;
    ++n;
  }
  ASSERT_GT(n, 20u);
  const double rms = std::sqrt(sum_sq / n);
  EXPECT_GT(rms, 0.005);
  EXPECT_LT(rms, 0.03);
}

TEST(SimDriveRuns, DriveRunningOffTheStreetIsAConfigError) {
  SimOptions o = ExactOptions();
  o.frames = 1000;
  try {
    SimulateDrive(o, TestScene(), test::ScratchDir());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("sim.frames"));
  }
}

}  // namespace
}  // namespace landmarker::sim
