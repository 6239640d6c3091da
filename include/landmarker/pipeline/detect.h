#pragma once
// Landmark detection on a map: the segmentation front end, then either the rule detector
// (poles) or a cluster filter followed by the random forest (the model's classes, e.g. pole and
// tree). Returns the landmarks and one decision per cluster (for clusters.csv / clusters.pcd).

#include "landmarker/config/fields.h"
#include "landmarker/core/point_cloud.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/pipeline/rule_detector.h"
#include "landmarker/segmentation/segment.h"

#include <string>
#include <vector>

namespace landmarker {

class ForestModel;

/// The `detect` configuration section.
struct DetectOptions {
  static constexpr const char* kSectionDoc =
      "landmark detection: the method, the model, and the filter that picks the clusters the\n"
      "forest classifies (the filter should be loose: the forest decides).";
  /// "forest" (classifier, default) or "rules" (the paper's pole rules).
  std::string method = "forest";
  /// Model file for method forest; empty = the shipped model (DefaultForestModelPath()).
  std::string model;
  /// Forest candidates must reach this height above the local ground [m].
  double filter_min_height = 1.0;
  /// Forest candidates must not be wider than this [m] (trees' crowns included).
  double filter_max_xy_extent = 10.0;
  /// Forest candidates must start at most this far above the local ground [m].
  double filter_max_base_gap = 1.5;
  /// ... or this far when something next to them may hide their foot [m].
  double filter_max_hidden_base_gap = 2.5;
  /// A forest decision below this score becomes "none" [0-1].
  double min_score = 0.0;

  void Visit(FieldVisitor& v) {
    v.Field("method", method, "forest = classifier (default), rules = the paper's pole rules",
            {"forest", "rules"});
    v.Field("model", model, "model file for method forest; empty = the shipped model");
    v.Field("filter_min_height", filter_min_height,
            "forest candidates reach at least this height above the ground [m]",
            Bounds{0.0, 100.0});
    v.Field("filter_max_xy_extent", filter_max_xy_extent,
            "forest candidates are at most this wide [m]", Bounds{0.0, 1000.0});
    v.Field("filter_max_base_gap", filter_max_base_gap,
            "forest candidates start at most this far above the ground [m]", Bounds{0.0, 100.0});
    v.Field("filter_max_hidden_base_gap", filter_max_hidden_base_gap,
            "... or this far when an object next to them may hide their foot [m]",
            Bounds{0.0, 100.0});
    v.Field("min_score", min_score, "forest decisions below this score become none [0-1]",
            kUnit);
  }
};

/// Everything detection uses (each part is its own configuration section).
struct DetectionOptions {
  SegmentationOptions segmentation;
  RuleOptions rules;
  DetectOptions detect;
  /// Problems of every part's cross-field rules (ranges are checked by the config loader).
  std::vector<std::string> Check();
};

struct ClusterDecision {
  int cluster_id = 0;             ///< position in segmentation.clusters + 1
  bool candidate = false;         ///< passed the forest filter (rules: always true)
  std::string class_name = "none";  ///< a landmark class, or "none"
  int class_index = -1;           ///< into DetectionResult::class_names; -1 for none
  double score = 0.0;             ///< vote fraction of class_name (rules: 1 or 0)
  std::vector<double> per_class;  ///< forest: vote fraction per model class
};

struct DetectionResult {
  std::string method;
  std::vector<std::string> class_names;  ///< landmark classes ("none" excluded)
  std::vector<std::string> model_classes;  ///< forest: the model's full class list
  SegmentationResult segmentation;
  std::vector<ClusterDecision> decisions;  ///< one per cluster
  LandmarkSet landmarks;                   ///< ids 1.., frame "map", map_offset = map origin
  double seconds_classify = 0.0;
  double seconds_total = 0.0;
};

/// `model` is required for method forest (an Error(kUsage) otherwise), ignored for rules.
DetectionResult DetectLandmarks(const PointCloud& map, const DetectionOptions& options,
                                const ForestModel* model);

}  // namespace landmarker
