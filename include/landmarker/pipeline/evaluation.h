#pragma once
// Scoring detected landmarks against ground truth: one-to-one matching per class in the xy
// plane (greedy by distance: the closest remaining pair is matched first, ties broken by ids),
// then TP/FP/FN, precision, recall, F1 and the median centroid and height errors of the matches.
// Optional range limit around a point, class filter and class aliases (e.g. score trees as
// poles against a pole-only ground truth). Ground truth of class "ignore" (kIgnoreClass) is
// don't-care: never a false negative, and a detection left unmatched within max_distance of it
// is no false positive either (it is counted in detections_ignored).

#include "landmarker/io/landmarks_json.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace landmarker {

struct EvaluationOptions {
  /// Largest xy distance of a match [m].
  double max_distance = 1.0;
  /// Only landmarks within this xy distance of `center` count (both sides) [m]; 0 = all.
  double range = 0.0;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  /// Classes to score; empty = every class that occurs in either set.
  std::vector<std::string> classes;
  /// (from, to): landmarks of class `from` are scored as `to` (applied to both sets).
  std::vector<std::pair<std::string, std::string>> aliases;
};

struct ClassEvaluation {
  std::string class_name;
  int true_positives = 0;
  int false_positives = 0;
  int false_negatives = 0;
  double precision = 0.0;   ///< TP / (TP + FP); 0 when nothing was detected
  double recall = 0.0;      ///< TP / (TP + FN); 0 when there is no ground truth
  double f1 = 0.0;
  /// Median xy distance of the matches [m] (NaN without matches).
  double median_xy_error = 0.0;
  /// Median |height - ground-truth height| over matches where both heights are > 0 [m] (NaN
  /// when there are none).
  double median_height_error = 0.0;
};

struct Match {
  std::string class_name;
  int pair = 0;  ///< which scan/map of a pooled evaluation (index into its pairs)
  int detection_id = 0;
  int ground_truth_id = 0;
  double xy_distance = 0.0;
};

struct EvaluationReport {
  std::vector<ClassEvaluation> classes;  ///< in the order of options.classes, else alphabetical
  ClassEvaluation overall;               ///< all classes pooled (class_name "all")
  std::vector<Match> matches;
  int detections_considered = 0;
  int ground_truth_considered = 0;  ///< without the don't-care entries
  int detections_ignored = 0;       ///< unmatched, but on a don't-care entry
};

EvaluationReport EvaluateLandmarks(const LandmarkSet& detections, const LandmarkSet& ground_truth,
                                   const EvaluationOptions& options = {});

/// One scan or map: detections and the ground truth they are matched with.
struct EvaluationPair {
  LandmarkSet detections;
  LandmarkSet ground_truth;
};
/// Several scans pooled: each pair is matched on its own (their frames are unrelated), the
/// counts and errors are summed over all of them.
EvaluationReport EvaluateLandmarks(const std::vector<EvaluationPair>& pairs,
                                   const EvaluationOptions& options = {});

/// A fixed-width table, one row per class plus "all".
std::string FormatEvaluationTable(const EvaluationReport& report);
/// JSON text: {"max_distance":..,"classes":[{...}],"overall":{...},"matches":[...]}.
std::string EvaluationToJson(const EvaluationReport& report, const EvaluationOptions& options);

}  // namespace landmarker
