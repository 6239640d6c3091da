#pragma once
// Thin parts of a landmark: branches, lamp arms, wires, any part of it that is a line in 3D.
// A LiDAR hits a thin branch on every scan line that crosses it, so the projected points of a
// tree with low branches fill the space between branch and trunk; a hull over them fills that
// space too, though the camera sees the background there. Points whose neighbourhood is a thin
// line are therefore drawn as what they are (segments between neighbours along the line) and
// only the rest of the landmark is hulled.
#include <Eigen/Core>

#include <cstdint>
#include <utility>
#include <vector>

namespace landmarker {

struct ThinPartOptions {
  /// Neighbourhood of a point in which its shape is judged; 0 = no thin parts [m].
  double radius_m = 0.3;
  /// Largest spread across the line (square root of the middle eigenvalue of the
  /// neighbourhood's covariance) of a thin part [m].
  double max_spread_m = 0.04;
  /// Smallest ratio of the spread along the line to the spread across it [-].
  double min_elongation = 3.0;
  /// Smallest angle of the line to vertical [deg].
  double min_tilt_deg = 20.0;
  /// Fewest neighbours (the point included) to judge a shape [-].
  int min_neighbours = 4;
  /// Points whose neighbourhood of radius_m is too small to show a shape (fewer than
  /// min_neighbours points, or spread over less than ~70 % of its diameter) are judged again
  /// in one this many times wider, and segments link thin points up to that radius: a far
  /// branch is hit in short patches, one per scan line crossing it, further apart than
  /// radius_m, so no neighbourhood of that size shows the line. 1 = one radius only [-].
  double wide_factor = 1.75;
};

struct ThinParts {
  std::vector<std::uint8_t> thin;  ///< per point: 1 = on a thin part
                                   /// Pairs of thin points (index, index) that are neighbours along
                                   /// their line: the segments
  /// to draw between them. Each pair once, smaller index first, sorted.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> links;
};

/// Finds the thin parts of one landmark's points. Deterministic (independent of thread count).
ThinParts FindThinParts(const std::vector<Eigen::Vector3f>& points,
                        const ThinPartOptions& options = {});

}  // namespace landmarker
