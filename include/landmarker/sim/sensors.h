#pragma once
// The simulated sensors. LiDAR: an HDL-64E-like head turning clockwise seen from above (as
// KITTI's, see dataset/point_time.h) through one revolution per frame, starting and ending
// facing backwards and facing forward at the frame stamp; every firing is cast from the sensor
// pose at its own time, so the car's motion smears the sweep exactly like the real sensor's. Points are written in the
// sensor frame of their own firing (KITTI raw is not motion compensated), ring by ring from the
// top beam down, in firing order. Cameras: rectified pinholes rendered by ray casting at the
// frame stamp, with a per-pixel landmark id from the same rays (full occlusion).

#include "landmarker/sim/scene.h"
#include "landmarker/sim/sim_options.h"
#include "landmarker/sim/trajectory.h"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

namespace landmarker::sim {

/// Beam elevations of the 64 lasers, top first [rad]: 32 from +2 to -8.33 deg, 32 from -8.83 to
/// -24.9 deg (the HDL-64E's upper and lower blocks).
const std::array<double, 64>& LidarElevations();

/// One sweep as the sensor reports it.
struct LidarScan {
  std::vector<float> xyzr;            ///< x y z reflectance per point (sensor frame at firing)
  std::vector<std::uint32_t> labels;  ///< SemanticKITTI: class | landmark id << 16
  std::vector<float> sweep_fraction;  ///< when each point was measured, in [0, 1)
  std::size_t beams = 0;              ///< rays cast
  std::size_t dropped = 0;            ///< returns lost to dropout or range limits
  std::size_t outliers = 0;           ///< spurious returns added
  std::size_t size() const { return labels.size(); }
};

/// Simulates one revolution from t_start to t_end (seconds on the trajectory's clock);
/// `noise_seed` makes the noise of this sweep (any thread count gives the same scan).
LidarScan SimulateScan(const SimScene& scene, const DriveTrajectory& trajectory,
                       const Eigen::Isometry3d& imu_from_velo, double t_start, double t_end,
                       const LidarSimOptions& options, std::uint64_t noise_seed);

/// One rendered camera image with its ground truth.
struct CameraView {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;        ///< row-major RGB, 8-bit sRGB
  std::vector<std::uint16_t> instance;  ///< landmark id per pixel (0 = none)
  /// The first landmark along each pixel's ray ignoring non-landmark occluders (0 = none):
  /// amodal masks, for the visible fraction.
  std::vector<std::uint16_t> amodal;
  std::vector<float> depth;             ///< distance along the pixel's ray [m] (inf = sky)
};

/// Renders a rectified camera: `projection` (P_rect, 3x4) maps points of the rectified cam-0
/// frame to pixels (pixel centres at integers), `world_from_rect` places that frame.
CameraView RenderCamera(const SimScene& scene, const Eigen::Isometry3d& world_from_rect,
                        const Eigen::Matrix<double, 3, 4>& projection, int width, int height);

/// The ray through pixel (u, v) of a camera, in the rectified cam-0 frame (unit direction).
Ray PixelRay(const Eigen::Matrix<double, 3, 4>& projection, double u, double v);

}  // namespace landmarker::sim
