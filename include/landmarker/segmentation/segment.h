#pragma once
// The detection front end as one call: outlier removal -> DoN -> Euclidean clustering ->
// column extraction -> stitching -> shaft continuation -> stem splitting -> per-cluster geometry, on a whole map. Returns the clusters (as indices into the
// map) with their geometry, and what each stage took and kept.

#include "landmarker/core/point_cloud.h"
#include "landmarker/segmentation/cluster_geometry.h"
#include "landmarker/segmentation/clustering.h"
#include "landmarker/segmentation/columns.h"
#include "landmarker/segmentation/don.h"
#include "landmarker/segmentation/outliers.h"
#include "landmarker/segmentation/shafts.h"
#include "landmarker/segmentation/stems.h"
#include "landmarker/segmentation/stitching.h"

#include <cstdint>
#include <string>
#include <vector>

namespace landmarker {

struct SegmentationOptions {
  OutlierOptions outliers;
  DonOptions don;
  ClusteringOptions clustering;
  ColumnOptions columns;
  StitchingOptions stitching;
  ShaftOptions shafts;
  StemOptions stems;
  ClusterGeometryOptions geometry;
};

struct Cluster {
  std::vector<std::uint32_t> indices;  ///< into the map, ascending
  ClusterGeometry geometry;
};

struct StageReport {
  std::string name;            ///< "outliers", "normals_small", "normals_large", ...
  double seconds = 0.0;
  std::size_t input = 0;       ///< points (or clusters) in
  std::size_t output = 0;      ///< points (or clusters) out
};

struct SegmentationResult {
  std::vector<Cluster> clusters;   ///< ordered by first map index; id = position + 1
  std::vector<StageReport> stages;
  std::size_t invalid_points = 0;  ///< NaN/Inf map points ignored
  /// |DoN| per map point (0 for outliers and invalid points).
  std::vector<float> don_magnitude;
};

/// Deterministic for any thread count. An empty map gives no clusters (not an error).
SegmentationResult Segment(const PointCloud& map, const SegmentationOptions& options = {});

}  // namespace landmarker
