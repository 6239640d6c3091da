#pragma once
// The 3D points of every landmark, in the map cloud's local coordinates, gathered once per run.
// Rule (ProjectionOptions::landmark_points = auto):
//   1. clusters: when a clusters cloud is given (detect's clusters.pcd beside landmarks.json),
//      a landmark's points are those whose `cluster` channel equals its cluster_id;
//   2. labels: otherwise, when the map carries labels whose instance ids (high 16 bits,
//      SemanticKITTI encoding) are the landmark ids (ground-truth landmarks of a labelled map:
//      at least half of the landmarks find points with their id near them), those points;
//   3. cylinder: otherwise the map points inside the landmark's vertical cylinder
//      (base, height, diameter, enlarged by cylinder_margin_m).
// A landmark that gets no points from rule 1 or 2 falls back to rule 3. Cluster points in the
// foot band (foot_band_m above the base) outside the stem's radius are dropped (weeds, grass).

#include "landmarker/core/point_cloud.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/projection/map_index.h"
#include "landmarker/projection/stem_model.h"
#include "landmarker/projection/thin_parts.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace landmarker {

struct LandmarkCloud {
  std::vector<Eigen::Vector3f> points;  ///< map cloud local coordinates [m]
  std::vector<float> footprint;         ///< per point [m]
  std::vector<Eigen::Vector3f> normal;  ///< per point, unit or zero (see MapIndex)
  ThinParts thin;                       ///< which points lie on thin parts (branches, arms)
  std::vector<StemSection> stem;        ///< the stem's cylinder sections; empty: none fitted
  std::vector<int> stem_section;        ///< per point, the section it lies on; -1 (or empty): none
  Eigen::Vector3f lo = Eigen::Vector3f::Zero();  ///< bounds [m]
  Eigen::Vector3f hi = Eigen::Vector3f::Zero();
  std::string source;                   ///< "clusters", "labels" or "cylinder"
};

struct LandmarkScene {
  /// The landmarks with centroid and base moved into the map cloud's local coordinates.
  std::vector<Landmark> landmarks;
  std::vector<LandmarkCloud> clouds;    ///< parallel to landmarks
  std::string source;                   ///< the rule used for most landmarks
  int fallbacks = 0;                    ///< landmarks that fell back to the cylinder rule
  /// Per landmark: 1 the LiDAR saw its top, 0 its top was out of the LiDAR's view, -1 unknown
  /// (set by MarkTopsSeen, top_seen.h; empty until then = unknown).
  std::vector<std::int8_t> top_seen;
};

/// Gathers the landmark points. `clusters` may be null (no clusters.pcd). `scan_positions`:
/// where the LiDAR stood while it scanned the map (ScanPositions); empty: unknown, and growth
/// keeps grow_step_m for every landmark. `scan_positions_by_index` (ScanPositionsByIndex),
/// with the map's source channel, gives the stem fit each point's ray; empty: unknown. Throws
/// ConfigError for landmark_points = clusters without a clusters cloud or = labels without map
/// labels.
LandmarkScene BuildLandmarkScene(const LandmarkSet& set, const PointCloud& map,
                                 const MapIndex& index, const PointCloud* clusters,
                                 const ProjectionOptions& options = {},
                                 const std::vector<Eigen::Vector3d>& scan_positions = {},
                                 const std::vector<Eigen::Vector3d>& scan_positions_by_index = {});

}  // namespace landmarker
