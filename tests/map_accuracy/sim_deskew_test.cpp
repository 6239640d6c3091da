// Map accuracy on a simulated drive (issue 5): landmark points of every sweep, moved into the
// map frame the way build-map does it (read, crop, deskew, transform), lie within 3 cm RMS of
// the exact ground-truth surfaces with deskew on, and clearly further without it. Links the
// simulator, hence its own folder.
#include "landmarker/dataset/drive.h"
#include "landmarker/mapping/deskew.h"
#include "landmarker/mapping/map_builder.h"
#include "landmarker/mapping/scan_filter.h"
#include "landmarker/sim/ground_truth.h"
#include "landmarker/sim/simulate.h"
#include "test_support.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

namespace landmarker {
namespace {

struct SurfaceError {
  double rms = 0.0;
  std::size_t points = 0;
};

SurfaceError Measure(const Drive& drive, const sim::LandmarkGeometry& geometry, bool deskew) {
  const MappingOptions options;
  const PoseAtTime pose_at = [&](std::int64_t t) { return MapFromLidarAt(drive, t); };
  double sum = 0.0;
  SurfaceError e;
  for (const auto& frame : drive.scans) {
    PointCloud scan = CropScan(LoadScan(drive, frame), options.ego_box, options.max_range);
    EXPECT_TRUE(scan.has_label());
    const auto moved =
        TransformSweep(scan, frame.stamp_ns, pose_at, Eigen::Vector3d::Zero(), deskew);
    EXPECT_EQ(moved.dropped, 0u);
    for (std::size_t i = 0; i < moved.cloud.size(); ++i) {
      const int id = static_cast<int>(moved.cloud.label[i] >> 16);
      if (id == 0 || !geometry.Find(id)) continue;
      const double d =
          sim::DistanceToLandmarkSurface(geometry, id, moved.cloud.points[i].cast<double>());
      sum += d * d;
      ++e.points;
    }
  }
  e.rms = e.points ? std::sqrt(sum / static_cast<double>(e.points)) : 0.0;
  return e;
}

TEST(SimulatedDrive, DeskewPutsLandmarksOnTheirTrueSurfaces) {
  sim::SimOptions options;  // default sensor noise (2 cm range sigma)
  options.frames = 4;
  options.cameras.enabled = false;
  options.lidar.azimuth_steps = 2000;
  const auto root = test::ScratchDir();
  const sim::SimSummary summary = sim::SimulateDrive(options, sim::ResolveScene(options), root);
  const Drive drive = OpenDrive(summary.drive_folder);
  ASSERT_EQ(drive.scans.size(), 4u);
  EXPECT_TRUE(ShouldDeskew(drive, MappingOptions()));  // on by default for the KITTI raw layout
  const auto geometry = sim::ReadLandmarkGeometry(root / "ground_truth" / "objects.json");
  const SurfaceError on = Measure(drive, geometry, true);
  const SurfaceError off = Measure(drive, geometry, false);
  std::cout << fmt::format(
      "simulated drive, {} landmark points: RMS distance to the true surfaces {:.4f} m with "
      "deskew, {:.4f} m without\n",
      on.points, on.rms, off.rms);
  ASSERT_GT(on.points, 1000u);
  EXPECT_LT(on.rms, 0.03);
  EXPECT_GT(off.rms, 3.0 * on.rms);
}

}  // namespace
}  // namespace landmarker
