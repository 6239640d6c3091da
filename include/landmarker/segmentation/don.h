#pragma once
// Difference of Normals (Ioannou et al. 2012): DoN = (n_small - n_large) / 2 from normals at a
// small and a large radius; |DoN| in [0, 1] is near 0 on surfaces that are flat at both scales
// (ground, facades) and large on objects small compared with the large radius (poles, trunks,
// signs). Points with |DoN| > threshold are kept, and so are points whose large neighbourhood is
// a vertical line: the upper part of a free-standing thin pole is a line at both radii, a line
// has no defined normal, and both normals then come out alike (|DoN| near 0) although the point
// is exactly what the stage should keep. Under a sign board the large neighbourhood is the
// board's plane, not a line, so the same test is also made on the small neighbourhood.

#include "landmarker/config/fields.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace landmarker {

struct DonOptions {
  static constexpr const char* kSectionDoc =
      "Difference of Normals: normals at radius_small and radius_large, |DoN| = |n_s - n_l| / 2,\n"
      "points above threshold are kept (ground and facades go). radius_small ~ the objects'\n"
      "cross-section (0.1-0.3 m for poles), radius_large ~ 10x that. A lower threshold keeps\n"
      "more of poles seen from one side (single scans); a higher one removes more of cars\n"
      "and bushes. 'consistent' orientation needs no viewpoint and is right for maps.\n"
      "Points whose radius_large neighbourhood is a vertical line (linearity >= line_linearity,\n"
      "axis within line_max_tilt_deg of vertical) are kept too: free-standing thin poles, whose\n"
      "|DoN| is near 0 above the ground. line_linearity 1 turns this off. Likewise points\n"
      "whose radius_small neighbourhood is a vertical line (small_line_linearity): a thin post\n"
      "under a sign board, whose large neighbourhood the board makes a plane.";
  /// Radius of the small-scale normals [m]: about the size of the objects to keep.
  double radius_small = 0.2;
  /// Radius of the large-scale normals [m]: about the size of the surfaces to remove; the DoN
  /// authors use a ratio of about 10.
  double radius_large = 2.0;
  /// Keep points with |DoN| above this [0-1].
  double threshold = 0.25;
  /// "consistent": the large normal is flipped to the side of the small one, so |DoN| depends
  /// only on the angle between them (right for maps seen from many positions);
  /// "viewpoint": both are flipped towards `viewpoint` (PCL's rule).
  std::string orientation = "consistent";
  /// Shared viewpoint for orientation "viewpoint" [m, map frame].
  std::vector<double> viewpoint = {0.0, 0.0, 0.0};
  /// Large-radius normals take boundary voxels whole by their centroid (see NormalOptions).
  bool approximate_large = true;
  /// Also keep points whose radius_large neighbourhood has at least this linearity
  /// ((l1 - l2) / l1) [0-1]; 1 keeps by |DoN| alone.
  double line_linearity = 0.9;
  /// ... and whose principal axis is within this angle of vertical [deg].
  double line_max_tilt_deg = 15.0;
  /// Also keep points whose radius_small neighbourhood is a vertical line this straight [0-1];
  /// 1 = off. A thin post under a sign board: the board makes its large neighbourhood a plane
  /// whose normal is horizontal like the line's arbitrary one, so |DoN| stays near 0.
  double small_line_linearity = 0.95;

  void Visit(FieldVisitor& v) {
    v.Field("radius_small", radius_small,
            "small normal radius [m]; about the cross-section of the objects to keep",
            Bounds{0.01, 10.0});
    v.Field("radius_large", radius_large,
            "large normal radius [m]; about the size of the flat surfaces to remove (ratio ~10)",
            Bounds{0.02, 50.0});
    v.Field("threshold", threshold,
            "keep points with |DoN| above this [0-1]; lower keeps more of curved surfaces",
            kUnit);
    v.Field("orientation", orientation,
            "normal orientation: consistent = large normal flipped to the small one's side "
            "(viewpoint-free), viewpoint = both towards 'viewpoint' (PCL)",
            {"consistent", "viewpoint"});
    v.Field("viewpoint", viewpoint, "shared viewpoint for orientation 'viewpoint' [m, map frame]",
            3, kAnyValue);
    v.Field("approximate_large", approximate_large,
            "large-radius normals: take voxels crossed by the sphere whole by their centroid "
            "(much faster, >99% of |DoN| within 0.05 of exact)");
    v.Field("line_linearity", line_linearity,
            "also keep points whose radius_large neighbourhood is a line this straight "
            "((l1-l2)/l1) [0-1]; 1 = off", kUnit);
    v.Field("line_max_tilt_deg", line_max_tilt_deg,
            "... and whose line is within this angle of vertical [deg]", Bounds{0.0, 90.0});
    v.Field("small_line_linearity", small_line_linearity,
            "also keep points whose radius_small neighbourhood is a vertical line this straight "
            "(a post under a sign board) [0-1]; 1 = off", kUnit);
  }
  std::vector<std::string> Check() {
    auto problems = CheckFields(*this);
    if (radius_large <= radius_small) problems.push_back("radius_large: must exceed radius_small");
    return problems;
  }
};

struct DonResult {
  /// |DoN| per input point; 0 where either normal is undefined (as PCL sets it).
  std::vector<float> magnitude;
  /// Input positions with magnitude > threshold or on a vertical line, ascending.
  std::vector<std::uint32_t> kept;
  std::size_t kept_as_line = 0;      ///< of `kept`, those kept only for being on a vertical line
  double seconds_small = 0.0;        ///< time of the small-radius normals [s]
  double seconds_large = 0.0;        ///< time of the large-radius normals [s]
};

DonResult ComputeDon(const std::vector<Eigen::Vector3f>& points, const DonOptions& options = {});

/// |(n_small - n_large) / 2| for one pair of unit normals (0 if either is NaN); with
/// `consistent`, n_large is first flipped to the side of n_small.
float DonMagnitude(const Eigen::Vector3f& n_small, const Eigen::Vector3f& n_large, bool consistent);

}  // namespace landmarker
