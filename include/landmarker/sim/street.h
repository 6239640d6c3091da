#pragma once
// The street's design geometry in the scene's world frame (ENU at the scene origin): a
// centreline with sinusoidal heading (gentle bends) and a sloped, undulating elevation, and the
// cross-section (cambered road, kerbs, sidewalks, flat ground beyond). Street coordinates are
// (s, d): arc length along the centreline and lateral offset, positive to the left.

#include "landmarker/sim/scene_options.h"

#include <Eigen/Core>

#include <vector>

namespace landmarker::sim {

class StreetGeometry {
 public:
  StreetGeometry() = default;
  /// `bend_phase` and `elevation_phase` [rad] are drawn from the seed.
  StreetGeometry(const StreetOptions& options, double bend_phase, double elevation_phase);

  const StreetOptions& options() const { return options_; }
  double length() const { return options_.length; }
  /// Half width of the road between the kerbs [m].
  double road_half_width() const { return options_.lane_width + options_.parking_width; }
  /// Lateral distance of the sidewalk's outer edge [m].
  double sidewalk_outer() const { return road_half_width() + options_.sidewalk_width; }

  double Heading(double s) const;        ///< [rad], 0 = east, counter-clockwise
  double Curvature(double s) const;      ///< [1/m], positive = turning left
  Eigen::Vector2d Centre(double s) const;  ///< centreline point in world xy [m]
  Eigen::Vector2d Tangent(double s) const;
  Eigen::Vector2d Left(double s) const;    ///< unit normal to the left
  double Elevation(double s) const;        ///< centreline height [m]
  double Gradient(double s) const;         ///< dElevation/ds
  /// Height of the design surface at (s, d) relative to Elevation(s): camber on the road,
  /// kerb step, flat beyond [m].
  double Profile(double d) const;
  /// World point at street coordinates (s, d) on the design surface, lifted by `up` [m].
  Eigen::Vector3d Point(double s, double d, double up = 0.0) const;

 private:
  StreetOptions options_;
  double bend_phase_ = 0.0;
  double elevation_phase_ = 0.0;
  double table_step_ = 1.0;
  double table_start_ = 0.0;
  std::vector<Eigen::Vector2d> table_;  ///< Centre() every table_step_ from table_start_
};

}  // namespace landmarker::sim
