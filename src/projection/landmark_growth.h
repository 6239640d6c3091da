#pragma once
// Growing landmark points into the map: detect's clusters (and the cylinder rule) miss parts of
// a landmark that its clustering dropped or that lie outside the cylinder, mostly the thin low
// branches of trees and the lower edge of crowns. Each landmark takes the map points connected
// to its own ones (gaps up to its step, at most reach_m of such steps away) that stand at least
// min_height_m above its base, or above the level ground around the base where that is lower (a
// far tree's cluster may start at its low branches; ground, kerbs, hedges, parked cars and
// weeds at its foot stay out),
// are not on a flat surface (the map index's planar voxels: walls, roofs; a voxel whose points
// lie along a line, one side of a thin branch, is no wall) and lie in no other
// landmark's voxels. With from_stem, growth also starts from the surface of the stem fitted to
// the landmark's points (stem_model.h), and passes through, without taking, the planar points
// near that stem: a branch that leaves a trunk on the side the LiDAR did not see starts a
// trunk's width from every map point of the trunk, beyond voxels that its root and the trunk's
// edge make planar; and where the scan positions show a side of the stem that no scan saw, the
// map points off that side up to a radius plus a step from the stem's surface are taken too (the
// trunk hides the branch near its root from everywhere). A landmark's step is step_m, or
// step_per_range times its distance from the nearest scan position where that is longer: the
// drive's LiDAR saw a far landmark with scan lines that far apart, and a branch that crosses
// them has its points further apart still.
#include "landmarker/projection/landmark_points.h"

#include <vector>

namespace landmarker {

struct GrowthOptions {
  double reach_m = 3.0;       ///< largest distance grown along connected points; 0 = off [m]
  double step_m = 0.2;        ///< largest gap between connected points [m]
  double step_per_range = 0.011;  ///< ... at least this times the distance from the nearest scan position [m/m]
  double min_height_m = 1.5;  ///< grown points stand at least this high above the base (or the lower level ground around it) [m]
  bool from_stem = true;      ///< grow from the fitted stem's surface too, through planar points near it [-]
};

/// Appends to each cloud (of landmarks[k]) the map points it grows into. `scan_positions`:
/// where the LiDAR stood (scan_positions.h); empty: every landmark's step is step_m, and no
/// side of a stem counts as unseen.
/// Deterministic.
void GrowLandmarkClouds(std::vector<LandmarkCloud>& clouds, const std::vector<Landmark>& landmarks,
                        const MapIndex& index, const GrowthOptions& options,
                        const std::vector<Eigen::Vector3d>& scan_positions = {});

}  // namespace landmarker
