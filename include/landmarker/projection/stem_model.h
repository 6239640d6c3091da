#pragma once
// A landmark's stem (a pole, a trunk) as a stack of short cylinder sections fitted to its map
// points, so that a camera can be given the stem's whole silhouette.
//
// Why: a map holds the side of a stem the LiDAR saw, from wherever it was when the stem was in
// range. A camera far away looks at the stem from another direction, and the projected hull of
// the seen half covers only part of its silhouette (on simulated drive 1 the far trees' masks
// sat 0.6 px beside the truth and missed its far edge). The silhouette of the fitted cylinder
// covers the side the LiDAR did not see.
//
// Method: the circle at breast height (features/stem_circle.h, which recovers centre and
// radius from a one-sided arc; fitted with the band's lean taken out) sets the radius; slices
// of slice_m up and down from it follow the axis (a leaning or bent trunk) by refitting only the
// centre, on the points within the radius (plus a margin) of the axis predicted from the slice
// before. The stem ends at a slice with too few such points, or where they are only a small
// share of the slice (a crown, a sign board). The silhouette is added to the landmark's hull,
// not put in its place, so a stem that ends early hides nothing; only where it is wide in the
// image do the points on it (StemSectionOf) leave the hull to it (projection.stem_points_*).

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <vector>

namespace landmarker {

/// A cylinder (or, when the axis leans, a slanted frustum of equal radii) between two circles.
struct StemSection {
  Eigen::Vector3f bottom = Eigen::Vector3f::Zero();  ///< centre of the lower circle [m]
  Eigen::Vector3f top = Eigen::Vector3f::Zero();     ///< centre of the upper circle [m]
  float radius = 0.0f;                               ///< [m]
};

struct StemModelOptions {
  /// Breast-height circle: it must cover at least this arc [deg], be at most this wide [m] and
  /// fit its inliers to this RMS [m] (as detect.stem_* for the landmark's position).
  double min_arc_deg = 90.0;
  double max_diameter_m = 0.6;
  double max_rms_m = 0.03;
  /// Height of the slices that follow the axis [m].
  double slice_m = 0.5;
  /// Points within radius + margin_m of the axis are the stem's [m].
  double margin_m = 0.05;
  /// A slice with fewer stem points, or with a smaller share of its points on the stem (a
  /// crown, a sign board), ends the stem [count], [-].
  int min_slice_points = 3;
  double min_stem_share = 0.5;
};

/// Sections from the lowest to the highest stem point; empty when the landmark has no stem
/// that a circle fits (a bush, a wall, too few points). `origins`: where the LiDAR stood when
/// it measured each point (parallel to points; non-finite where unknown; empty: all unknown);
/// with them the breast-height circle is refitted along the rays (RefitStemCircleAlongRays),
/// which takes out the thin bias that range noise gives a one-sided arc.
std::vector<StemSection> FitStemModel(const std::vector<Eigen::Vector3f>& points,
                                      const StemModelOptions& options = {},
                                      const std::vector<Eigen::Vector3f>& origins = {});

/// The points FitStemModel fits its breast-height circle to: those kStemBandLow-kStemBandHigh
/// (stem_circle.h) above the lowest finite point.
struct StemBand {
  float z_min = 0.0f;                ///< the lowest finite point's z [m]; +inf when none
  std::vector<std::size_t> indices;  ///< of the points in the band, in order
};
StemBand StemBandOf(const std::vector<Eigen::Vector3f>& points);

/// Horizontal position of the section's axis at height z (within its height: sections have a
/// vertical extent, FitStemModel).
Eigen::Vector2f StemAxisAt(const StemSection& section, float z);

/// Horizontal distance of p from the section's axis at p's height; none outside its height.
std::optional<float> StemAxisDistance(const StemSection& section, const Eigen::Vector3f& p);

/// Per point, the index of the section whose cylinder, widened by margin_m, holds it; -1 for
/// points off the stem (a crown, branches, a sign) and for points outside every section's
/// height.
std::vector<int> StemSectionOf(const std::vector<StemSection>& stem,
                               const std::vector<Eigen::Vector3f>& points, double margin_m);

}  // namespace landmarker
