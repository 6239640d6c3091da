#pragma once
// The `poses` configuration section: how GNSS/INS fixes become poses (convention, origin) and
// how far the trajectory may be interpolated and extrapolated.

#include "landmarker/config/fields.h"
#include "landmarker/geo/trajectory.h"

#include <cmath>
#include <string>
#include <vector>

namespace landmarker {

struct PoseOptions {
  /// "enu": WGS84 tangent plane at the origin (GeographicLib); "kitti_mercator": the KITTI
  /// devkit/pykitti spherical Mercator poses (for comparing with published KITTI results).
  std::string convention = "enu";
  /// Geodetic origin of the map frame [lat deg, lon deg, alt m]; empty = the first fix used.
  std::vector<double> origin;
  /// Neighbouring pose samples further apart than this are a hole: no pose in between [s].
  double max_gap = 0.2;
  /// How far before the first / after the last pose sample a pose is extrapolated [s].
  double max_extrapolation = 0.1;

  void Visit(FieldVisitor& v) {
    v.Field("convention", convention,
            "enu = WGS84 tangent plane at the origin; kitti_mercator = KITTI devkit/pykitti poses",
            {"enu", "kitti_mercator"});
    v.Field("origin", origin,
            "geodetic origin of the map frame [latitude deg, longitude deg, altitude m]; "
            "[] = the first GNSS/OXTS fix used",
            0, kAnyValue);
    v.Field("max_gap", max_gap,
            "pose samples further apart than this leave a hole (no pose, frames dropped) [s]",
            kPositive);
    v.Field("max_extrapolation", max_extrapolation,
            "how far beyond the first/last pose sample poses are extrapolated [s]", kNonNegative);
  }

  std::vector<std::string> Check() {
    auto problems = CheckFields(*this);
    if (!origin.empty() && origin.size() != 3) {
      problems.push_back("origin: must be [] or [latitude, longitude, altitude]");
    } else if (origin.size() == 3 && (std::abs(origin[0]) > 90.0 || std::abs(origin[1]) > 180.0)) {
      problems.push_back("origin: latitude must be in [-90, 90] and longitude in [-180, 180]");
    }
    return problems;
  }

  TrajectoryLimits limits() const {
    return {static_cast<std::int64_t>(std::llround(max_gap * 1e9)),
            static_cast<std::int64_t>(std::llround(max_extrapolation * 1e9))};
  }
};

}  // namespace landmarker
