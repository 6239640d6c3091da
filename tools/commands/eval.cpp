// landmarker eval: precision / recall / F1 of detected landmarks against ground truth.
#include "cli.h"

#include "landmarker/core/error.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/core/log.h"
#include "landmarker/pipeline/evaluation.h"
#include "landmarker/pipeline/observed.h"

#include <fmt/format.h>

#include <cstdio>
#include <sstream>

namespace landmarker::cli {
namespace {

int RunEval(Invocation& invocation) {
  const std::vector<std::string> landmarks_paths = invocation.All("--landmarks");
  const std::vector<std::string> truth_paths = invocation.All("--ground-truth");
  if (landmarks_paths.empty()) throw UsageError("--landmarks is required");
  if (truth_paths.empty()) throw UsageError("--ground-truth is required");
  const std::vector<std::string> map_paths = invocation.All("--observed-in");
  if (truth_paths.size() != landmarks_paths.size() ||
      (!map_paths.empty() && map_paths.size() != landmarks_paths.size())) {
    throw UsageError(fmt::format(
        "give --landmarks, --ground-truth (and --observed-in) once per scan, in the same order: "
        "got {}, {} and {}", landmarks_paths.size(), truth_paths.size(), map_paths.size()));
  }
  EvaluationOptions options;
  options.max_distance = invocation.GetDouble("--max-distance", 1.0);
  if (!(options.max_distance > 0.0)) throw UsageError("--max-distance must be positive");
  options.range = invocation.GetDouble("--range", 0.0);
  if (options.range < 0.0) throw UsageError("--range must not be negative");
  if (auto center = invocation.Get("--center")) {
    const auto parts = SplitCommaList(*center);
    try {
      if (parts.size() != 2) throw std::invalid_argument("count");
      options.center = {std::stod(parts[0]), std::stod(parts[1])};
    } catch (const std::exception&) {
      throw UsageError(fmt::format("--center needs X,Y, got '{}'", *center));
    }
  }
  if (auto classes = invocation.Get("--classes")) options.classes = SplitCommaList(*classes);
  for (const auto& alias : invocation.All("--alias")) {
    const auto eq = alias.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == alias.size()) {
      throw UsageError(fmt::format("--alias needs FROM=TO, got '{}'", alias));
    }
    options.aliases.emplace_back(alias.substr(0, eq), alias.substr(eq + 1));
  }
  ObservedOptions observed;
  observed.min_points = static_cast<int>(invocation.GetInt("--min-points", observed.min_points));
  if (observed.min_points < 1) throw UsageError("--min-points must be >= 1");
  observed.seen_heights = invocation.Has("--seen-heights");
  if (observed.seen_heights && map_paths.empty()) throw UsageError("--seen-heights needs --observed-in");
  std::vector<EvaluationPair> pairs;
  for (std::size_t i = 0; i < landmarks_paths.size(); ++i) {
    EvaluationPair pair{ReadLandmarksJson(landmarks_paths[i]), ReadLandmarksJson(truth_paths[i])};
    if (!map_paths.empty()) {
      const CloudReadResult map = ReadCloudFile(map_paths[i]);
      if (observed.seen_heights && !map.cloud.has_label()) {
        throw InputError(map_paths[i], "--seen-heights needs a map with a label field (landmark id "
                                       "in the upper 16 bits: bench_label_accuracy --labelled-map)");
      }
      const std::size_t before = pair.ground_truth.landmarks.size();
      pair.ground_truth = ObservedLandmarks(pair.ground_truth, map.cloud, observed);
      LogInfo("{}: {} of {} ground-truth landmarks observed (>= {} points within {} m)",
              map_paths[i], pair.ground_truth.landmarks.size(), before, observed.min_points,
              observed.radius);
    }
    pairs.push_back(std::move(pair));
  }
  const EvaluationReport report = EvaluateLandmarks(pairs, options);
  const std::string text = invocation.Has("--json") ? EvaluationToJson(report, options)
                                                    : FormatEvaluationTable(report);
  std::fputs(text.c_str(), stdout);
  return 0;
}

const bool kRegistered = Register({
    .name = "eval",
    .summary = "precision, recall and F1 of landmarks against ground truth",
    .description =
        "Matches detections to ground truth one-to-one per class in the xy plane (greedy: the\n"
        "closest pair first) within --max-distance, and prints per class TP, FP, FN, precision,\n"
        "recall, F1 and the median xy and height errors of the matches. Both files use the\n"
        "landmarks.json schema (ground truth needs only class and centroid). --alias tree=pole\n"
        "scores trees as poles (PRBonn's pole ground truth counts trunks as pole-like).\n"
        "Ground truth of class 'ignore' is don't-care (what a person labelling by eye could\n"
        "not check): an unmatched detection on it is no false positive.\n"
        "Make ground truth from labelled scans with 'landmarker gt-from-labels'. --observed-in\n"
        "MAP scores only the ground truth the map observed (at least --min-points map points\n"
        "more than 0.5 m above the ground within 0.5 m of it): a simulator lists landmarks\n"
        "seen from far away that a cropped map never holds. --seen-heights (with a MAP whose\n"
        "points carry their landmark's id, as the simulator labels them) scores heights against\n"
        "the part of each landmark the map saw, not its true top. Several scans: repeat --landmarks\n"
        "and --ground-truth (and --observed-in) once per scan, in the same order; each scan is\n"
        "matched on its own and the figures are pooled.",
    .options = {{"--landmarks", "FILE", "detected landmarks.json (required; one per scan)", true},
                {"--ground-truth", "FILE", "ground-truth landmarks.json (required; one per scan)", true},
                {"--max-distance", "M", "largest xy distance of a match (default 1.0)"},
                {"--range", "M", "only landmarks within M of --center count (default: all)"},
                {"--center", "X,Y", "center of --range in the map frame (default 0,0)"},
                {"--classes", "A,B", "classes to score (default: all present)"},
                {"--alias", "FROM=TO", "score class FROM as TO in both files", true},
                {"--observed-in", "MAP", "score only ground truth this map observed", true},
                {"--min-points", "N", "points a landmark needs in MAP to count (default 20)"},
                {"--seen-heights", "", "true heights cut to what MAP saw (needs labels in MAP)"},
                {"--json", "", "machine-readable output"}},
    .run = RunEval,
});

}  // namespace
}  // namespace landmarker::cli
