#pragma once
// Range noise on an accumulated landmark: a map made of many sweeps holds, for each patch of a
// surface, the samples of many scans, and the outermost of them (two to three sigma of the
// range noise outside the surface) make the landmark's outline. Seen from the camera, the side
// of a pole that earlier sweeps hit head-on is its silhouette now, so its mask comes out a few
// centimetres too wide there. Pulling each point that lies far off the plane through its
// neighbours back towards it (a clipped first-order moving least squares step) takes most of
// that shell off.
#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace landmarker {

struct SurfaceNoiseOptions {
  /// Neighbourhood of a point whose plane it is pulled towards; 0 = leave the points as they
  /// are [m].
  double radius_m = 0.1;
  /// Fewest neighbours (the point included) for a plane [-].
  int min_neighbours = 8;
  /// The neighbourhood is a surface when its spread in the plane (square root of the middle
  /// covariance eigenvalue) is at least min_width times the radius (a disc's is 0.5; a single
  /// scan line's is small, and any plane through it would do) and at least min_flatness times
  /// its spread across it (the smallest): lines (branches, wires) and blobs are left alone [-].
  double min_width = 0.2;
  double min_flatness = 1.5;
  /// Points within this many spreads across (the neighbourhood's RMS distance from its plane)
  /// of the plane stay; farther ones are pulled to the band's edge. Moving every point onto
  /// the plane (0) flattens curved surfaces: the plane through a pole's neighbourhood lies
  /// inside the pole, by about radius^2 / (8 rho) on a cylinder of radius rho [-].
  double keep_spread = 0.5;
  /// Largest move of a point [m].
  double max_shift_m = 0.06;
};

struct SurfaceNoiseResult {
  std::vector<Eigen::Vector3f> points;  ///< the points, in the input's order
  std::size_t moved = 0;                ///< points pulled towards their plane
};

/// Pulls each point lying more than keep_spread spreads off the plane fitted to its neighbours
/// within radius_m (the input points, before any is moved) back to that distance.
/// Deterministic.
SurfaceNoiseResult SmoothSurfaceNoise(const std::vector<Eigen::Vector3f>& points,
                                      const SurfaceNoiseOptions& options = {});

}  // namespace landmarker
