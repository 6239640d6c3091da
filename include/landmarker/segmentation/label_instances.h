#pragma once
// Ground-truth landmarks from per-point semantic labels (SemanticKITTI encoding: semantic class in
// the low 16 bits): pole and traffic-sign points clustered into pole instances, trunk points into
// tree instances (optionally with the crown points above them for the height). Only what the
// cloud observed becomes ground truth: an instance needs min_points labelled points.

#include "landmarker/config/fields.h"
#include "landmarker/segmentation/cluster_geometry.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace landmarker {

struct LabelGroundTruthOptions {
  static constexpr const char* kSectionDoc =
      "ground truth from per-point semantic labels (landmarker gt-from-labels): pole and sign\n"
      "points clustered into poles, trunk points into trees (with their crown for the height).";
  /// Semantic ids that make pole instances (SemanticKITTI: 80 pole, 81 traffic-sign).
  std::vector<double> pole_labels = {80, 81};
  /// Semantic ids that make tree instances (71 trunk).
  std::vector<double> trunk_labels = {71};
  /// Semantic id of crowns (70 vegetation), attached to the trunk below them when attach_crowns.
  int crown_label = 70;
  bool attach_crowns = true;
  /// Crown points within this horizontal distance of a trunk's axis belong to it [m].
  double crown_radius = 2.5;
  /// Labelled points closer than this form one instance [m].
  double tolerance = 0.5;
  /// Smallest instance [points].
  int min_points = 10;
  /// A pole instance needs this many points of the first pole label (a sign alone on a wall is
  /// no pole) [points].
  int min_pole_points = 5;
  /// Keep instances whose centroid is within this horizontal distance of `center` [m]; 0 = all.
  double range = 0.0;
  std::vector<double> center = {0.0, 0.0};

  void Visit(FieldVisitor& v) {
    v.Field("pole_labels", pole_labels, "semantic ids clustered into pole instances", 0,
            Bounds{0, 65535});
    v.Field("trunk_labels", trunk_labels, "semantic ids clustered into tree instances", 0,
            Bounds{0, 65535});
    v.Field("crown_label", crown_label, "semantic id of crowns attached to the trunk below",
            Bounds{0, 65535});
    v.Field("attach_crowns", attach_crowns, "attach crown points to trunks (tree height)");
    v.Field("crown_radius", crown_radius, "crown points within this of a trunk's axis [m]",
            Bounds{0.0, 20.0});
    v.Field("tolerance", tolerance, "labelled points closer than this form one instance [m]",
            Bounds{0.01, 10.0});
    v.Field("min_points", min_points, "smallest instance [points]", Bounds{1, 1e9});
    v.Field("min_pole_points", min_pole_points,
            "points of the first pole label a pole instance needs [points]", Bounds{0, 1e9});
    v.Field("range", range, "keep instances within this xy distance of center [m]; 0 = all",
            kNonNegative);
    v.Field("center", center, "center of the range [m]", 2, kAnyValue);
  }
};

struct LabelledInstance {
  std::string class_name;              ///< "pole" or "tree"
  std::vector<std::uint32_t> indices;  ///< its points (crown included for trees), ascending
  ClusterGeometry geometry;            ///< of the pole, or of the trunk with its crown
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< centroid of the pole/trunk points [m]
};

/// `semantic[i]` is the label of `points[i]` (full SemanticKITTI words are fine: the low 16 bits
/// are used). Instances are ordered poles first, then trees, each by first point index.
std::vector<LabelledInstance> InstancesFromLabels(const std::vector<Eigen::Vector3f>& points,
                                                  const std::vector<std::uint32_t>& semantic,
                                                  const LabelGroundTruthOptions& options = {});

}  // namespace landmarker
