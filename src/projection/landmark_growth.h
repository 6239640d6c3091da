#pragma once
// Growing landmark points into the map: detect's clusters (and the cylinder rule) miss parts of
// a landmark that its clustering dropped or that lie outside the cylinder, mostly the thin low
// branches of trees and the lower edge of crowns. Each landmark takes the map points connected
// to its own ones (gaps up to step_m, at most reach_m of such steps away) that stand at least
// min_height_m above its base, or above the level ground around the base where that is lower (a
// far tree's cluster may start at its low branches; ground, kerbs, hedges, parked cars and
// weeds at its foot stay out),
// are not on a flat surface (the map index's planar voxels: walls, roofs) and lie in no other
// landmark's voxels.
#include "landmarker/projection/landmark_points.h"

#include <vector>

namespace landmarker {

struct GrowthOptions {
  double reach_m = 3.0;       ///< largest distance grown along connected points; 0 = off [m]
  double step_m = 0.2;        ///< largest gap between connected points [m]
  double min_height_m = 1.5;  ///< grown points stand at least this high above the base (or the lower level ground around it) [m]
};

/// Appends to each cloud (of landmarks[k]) the map points it grows into. Deterministic.
void GrowLandmarkClouds(std::vector<LandmarkCloud>& clouds, const std::vector<Landmark>& landmarks,
                        const MapIndex& index, const GrowthOptions& options);

}  // namespace landmarker
