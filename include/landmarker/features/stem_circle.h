#pragma once
// The circle a stem's horizontal cross-section lies on: the trunk diameter foresters measure at
// breast height, from the points of a pole or trunk as a LiDAR sees it (usually one side only,
// range noise of a few cm, a branch or a weed among them). The widths of the shape features are
// RMS spreads, which fall short by a quarter for a half-seen stem; a circle fit recovers the
// diameter from the arc, so a 0.33 m trunk and a 0.27 m utility pole stay apart.
//
// Method: of the algebraic (Kasa) least-squares circle and the circles through a few hundred
// point triplets (drawn by a generator seeded from the input, so the same points give the same
// circle), the one most points lie near starts a few rounds of geometric Gauss-Newton on the
// points within a residual band (outliers out).

#include <Eigen/Core>

#include <vector>

namespace landmarker {

struct StemCircle {
  bool valid = false;        ///< enough inliers and a well-conditioned fit
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double diameter = 0.0;     ///< [m]
  double rms = 0.0;          ///< RMS radial residual of the inliers [m]
  double arc_deg = 0.0;      ///< angle the inliers cover around the centre [deg], 360 = all round
  int inliers = 0;
};

struct StemCircleOptions {
  /// Points whose radial residual exceeds min_band_m, in later rounds max(min_band_m,
  /// band_sigmas * the residual spread of the previous round's inliers), are left out [m], [-].
  double min_band_m = 0.04;
  double band_sigmas = 2.5;
  /// Fewer inliers than this give an invalid circle [count].
  int min_inliers = 6;
  /// Circles wider than this are not stems (a hedge, a wall's arc) [m].
  double max_diameter_m = 3.0;
};

/// Fits the stem circle to horizontal coordinates (any origin; non-finite points are ignored).
StemCircle FitStemCircle(const std::vector<Eigen::Vector2d>& xy, const StemCircleOptions& options = {});

/// Refits `circle` (FitStemCircle of xy) to the points' ranges along their rays. origins[i] is
/// where the LiDAR stood when it measured xy[i] (horizontal; non-finite: unknown). Why: range
/// noise moves a point along its ray, and on the one-sided arc of a thin stem the distances to
/// the centre then fit a circle that is too small (simulated lamp posts of 0.14-0.19 m came out
/// 0.01-0.03 m thin). The refit uses the points within the circle's inlier band that have an
/// origin outside it, each by its range to the circle's front along its ray (near-tangent rays
/// by their distance to the circle, as their range is ill-conditioned). `circle` comes back
/// unchanged when fewer than min_inliers points have an origin, or when the refit does not
/// settle on a circle near it; otherwise with the new centre, diameter and the RMS of the range
/// residuals.
StemCircle RefitStemCircleAlongRays(const std::vector<Eigen::Vector2d>& xy,
                                    const std::vector<Eigen::Vector2d>& origins,
                                    const StemCircle& circle, const StemCircleOptions& options = {});

/// Height band of the stem circle above an object's lowest point: above weeds and kerbs at
/// the foot, below the crowns of most trees [m].
inline constexpr double kStemBandLow = 0.8;
inline constexpr double kStemBandHigh = 2.2;

/// The stem circle of an object cloud (z up): fitted to its points kStemBandLow-kStemBandHigh
/// above its lowest finite point. The circle is in the points' own (local) frame.
StemCircle FitStemAtBreastHeight(const std::vector<Eigen::Vector3f>& points);

}  // namespace landmarker
