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
  /// Weights of the forest's votes before its decision, entries "class=weight" (e.g. "pole=2":
  /// a cluster is a pole when twice its pole votes beat every other class's votes). Classes
  /// not listed weigh 1; the score stays the class's unweighted vote fraction. A prior shift
  /// for data unlike the training data; empty = the forest's majority.
  std::vector<std::string> vote_weights;
  /// Which forest decisions the pole rules (the `rules` section) may turn into "pole": "off",
  /// "none" (a candidate the forest rejects but the rules accept) or "any" (also one the
  /// forest calls another class). Needs a model with a "pole" class.
  std::string rule_poles = "off";
  /// Where a circle fits the landmark's points 0.8-2.2 m above its lowest one (the stem at
  /// breast height, features/stem_circle.h), its centre is the xy of the landmark's centroid
  /// and base and its diameter the landmark's diameter: the stem's axis, not the mean of a
  /// crown seen from one side. Circles covering less of an arc, or wider, are not used.
  bool stem_position = true;
  /// Smallest arc the stem circle's points cover [deg].
  double stem_min_arc_deg = 90.0;
  /// Widest stem circle used [m].
  double stem_max_diameter = 0.6;
  /// Largest RMS distance of the circle's points from it [m].
  double stem_max_rms = 0.03;
  /// Largest ratio of the circle's diameter to the cluster's cross-section diameter (a stem
  /// seen from one side has a cross-section of about 0.77 of its diameter; a circle much wider
  /// ran through clutter beside the stem) [-].
  double stem_max_width_ratio = 1.5;
  /// A landmark whose base lies within the fitted stem circle (plus stem_piece_margin_m) of a
  /// landmark with more points is a piece of it, not a landmark of its own: the clustering
  /// split one trunk into the sides the LiDAR saw from two places. Two objects cannot stand in
  /// one stem; twin posts 0.5 m apart are not pieces.
  bool drop_stem_pieces = true;
  /// ... margin around the stem circle for the range noise of its points [m].
  double stem_piece_margin_m = 0.1;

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
    v.Field("vote_weights", vote_weights,
            "weights of the forest's votes before its decision, entries class=weight (e.g. "
            "[pole=2]); unlisted classes weigh 1, scores stay unweighted vote fractions");
    v.Field("rule_poles", rule_poles,
            "forest decisions the pole rules (section rules) turn into pole: off, none (the "
            "forest rejects it) or any (also when it says another class)",
            {"off", "none", "any"});
    v.Field("stem_position", stem_position,
            "place landmarks on the centre of the circle their stem's points lie on at 0.8-2.2 m "
            "(and take its diameter) instead of the mean of their points");
    v.Field("stem_min_arc_deg", stem_min_arc_deg,
            "stem position: smallest arc the circle's points cover [deg]", Bounds{0.0, 360.0});
    v.Field("stem_max_diameter", stem_max_diameter, "stem position: widest circle used [m]",
            Bounds{0.0, 10.0});
    v.Field("stem_max_rms", stem_max_rms,
            "stem position: largest RMS distance of the circle's points from it [m]",
            Bounds{0.0, 1.0});
    v.Field("stem_max_width_ratio", stem_max_width_ratio,
            "stem position: largest ratio of the circle's diameter to the cluster's "
            "cross-section diameter [-]",
            Bounds{1.0, 100.0});
    v.Field("drop_stem_pieces", drop_stem_pieces,
            "a landmark standing within the fitted stem circle of one with more points is a "
            "piece of it (a trunk split into the sides seen from two places), not a landmark");
    v.Field("stem_piece_margin_m", stem_piece_margin_m,
            "stem pieces: margin around the stem circle [m]", Bounds{0.0, 1.0});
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
  bool by_rules = false;          ///< forest: the pole rules overrode the forest (rule_poles)
  /// Cluster id of the landmark whose stem this one stands in (drop_stem_pieces); 0 = none.
  int piece_of = 0;
};

struct DetectionResult {
  std::string method;
  std::vector<std::string> class_names;  ///< landmark classes ("none" excluded)
  std::vector<std::string> model_classes;  ///< forest: the model's full class list
  SegmentationResult segmentation;
  std::vector<ClusterDecision> decisions;  ///< one per cluster
  LandmarkSet landmarks;                   ///< ids 1.., frame "map", map_offset = map origin
  /// Every candidate (forest: passed the filter; rules: every cluster) as a landmark record
  /// with its decision, class "none" included, id = cluster_id: what a person looks at to
  /// correct clusters.csv (`label` draws it like landmarks.json).
  LandmarkSet candidates;
  double seconds_classify = 0.0;
  double seconds_total = 0.0;
};

/// `model` is required for method forest (an Error(kUsage) otherwise), ignored for rules.
DetectionResult DetectLandmarks(const PointCloud& map, const DetectionOptions& options,
                                const ForestModel* model);

}  // namespace landmarker
