#pragma once
// Metric shape features of one object cloud (z up): size, orientation and a vertical profile of
// the cross-section. Unlike ESF and the eigenvalue ratios these keep absolute scale, and the
// bottom-anchored ones (widths at 0-1 m and 1-2 m above the lowest point, the stem's circle at
// breast height) still describe a pole or a trunk whose top a single HDL-64 scan cut off at
// 2-2.5 m.

#include <Eigen/Core>

#include <array>
#include <vector>

namespace landmarker {

/// Equal-height slices of the vertical profile.
inline constexpr int kProfileSlices = 5;

struct ShapeFeatures {
  double height = 0.0;        ///< z extent (max - min) [m]
  double extent_major = 0.0;  ///< xy extent along the main horizontal axis [m]
  double extent_minor = 0.0;  ///< xy extent across it [m]
  double verticality = 0.0;   ///< angle between the principal 3D axis and z [deg], 0 = vertical
  double log_points = 0.0;    ///< log10 of the point count
  /// Per slice (bottom first): its width (see ProfileWidth) [m].
  std::array<double, kProfileSlices> slice_width{};
  std::array<double, kProfileSlices> slice_fraction{};  ///< share of the points per slice
  /// Largest horizontal offset of a slice's centre from the object's (see ProfileWidth) [m].
  double axis_wander = 0.0;
  double width_0_1m = 0.0;    ///< width (as slice_width) of the points 0-1 m above the lowest [m]
  double width_1_2m = 0.0;    ///< same for 1-2 m above the lowest point [m]
  /// Diameter of the circle fitted to the points 0.8-2.2 m above the lowest (the stem at
  /// breast height, FitStemAtBreastHeight in stem_circle.h); 0 when no circle fits [m].
  double stem_diameter = 0.0;
  /// Angle around that circle its inliers cover; 0 when no circle fits [deg].
  double stem_arc_deg = 0.0;
};


/// How the vertical profile measures the width and the centre of a band of points.
enum class ProfileWidth {
  /// Twice the RMS horizontal distance to the band's mean; the centre is the mean.
  kRms,
  /// Twice the median horizontal distance to the band's median point (coordinate-wise, in the
  /// object's horizontal principal axes, so turning the object changes nothing). A minority of
  /// clutter in a post's cluster (a fence piece, leaves, kerb points) leaves it alone, where it
  /// doubles the RMS width.
  kMedian,
};

/// Computes the features; an empty input gives all zeros.
ShapeFeatures ComputeShapeFeatures(const std::vector<Eigen::Vector3f>& points,
                                   ProfileWidth width = ProfileWidth::kRms);

}  // namespace landmarker
