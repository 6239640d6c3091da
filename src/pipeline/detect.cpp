#include "landmarker/pipeline/detect.h"

#include "landmarker/classify/forest.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/features/stem_circle.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <optional>

namespace landmarker {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The stem circle of a cluster, when it is trustworthy enough to place the landmark.
std::optional<StemCircle> StemOf(const PointCloud& map, const Cluster& cluster, const DetectOptions& o) {
  std::vector<Eigen::Vector3f> points;
  points.reserve(cluster.indices.size());
  for (const std::uint32_t i : cluster.indices) points.push_back(map.points[i]);
  const StemCircle stem = FitStemAtBreastHeight(points);
  if (!stem.valid || stem.arc_deg < o.stem_min_arc_deg || stem.diameter > o.stem_max_diameter ||
      stem.rms > o.stem_max_rms ||
      stem.diameter > o.stem_max_width_ratio * cluster.geometry.diameter) {
    return std::nullopt;
  }
  return stem;
}

// detect.vote_weights as class -> weight; each malformed entry adds a problem.
std::map<std::string, double> ParseVoteWeights(const std::vector<std::string>& entries,
                                               std::vector<std::string>* problems) {
  std::map<std::string, double> weights;
  for (const std::string& entry : entries) {
    const auto eq = entry.find('=');
    const std::string name = eq == std::string::npos ? "" : entry.substr(0, eq);
    double weight = 0.0;
    bool ok = !name.empty();
    if (ok) {
      const std::string number = entry.substr(eq + 1);
      char* end = nullptr;
      weight = std::strtod(number.c_str(), &end);
      ok = !number.empty() && end == number.c_str() + number.size() && std::isfinite(weight) &&
           weight > 0.0 && weight <= 1000.0;
    }
    if (!ok) {
      if (problems) {
        problems->push_back(fmt::format(
            "vote_weights: '{}' is not class=weight with a weight in (0, 1000]", entry));
      }
      continue;
    }
    if (!weights.emplace(name, weight).second && problems) {
      problems->push_back(fmt::format("vote_weights: class '{}' is given twice", name));
    }
  }
  return weights;
}

// The model class with the largest weighted vote (the first on a tie, as the forest's own
// majority), or -1 when no weight differs from 1 and the forest's decision stands, or when
// there are no votes (a cluster without a valid ESF).
int WeightedClass(const std::vector<double>& votes, const std::vector<double>& weights) {
  if (votes.empty() ||
      std::all_of(weights.begin(), weights.end(), [](double w) { return w == 1.0; })) {
    return -1;
  }
  std::vector<double> weighted(votes.size());
  std::transform(votes.begin(), votes.end(), weights.begin(), weighted.begin(), std::multiplies<>());
  return static_cast<int>(std::max_element(weighted.begin(), weighted.end()) - weighted.begin());
}

bool PassesForestFilter(const ClusterGeometry& g, const DetectOptions& o) {
  return g.height >= o.filter_min_height && g.xy_extent <= o.filter_max_xy_extent &&
         StandsOnGround(g, o.filter_max_base_gap, o.filter_max_hidden_base_gap);
}

void DecideByRules(const DetectionOptions& options, DetectionResult& result) {
  result.class_names = {"pole"};
  for (std::size_t c = 0; c < result.segmentation.clusters.size(); ++c) {
    ClusterDecision& d = result.decisions[c];
    d.candidate = true;
    if (IsRulePole(result.segmentation.clusters[c].geometry, options.rules)) {
      d.class_name = "pole";
      d.class_index = 0;
      d.score = 1.0;
    }
  }
}

// detect.rule_poles: the pole rules turn a forest decision into "pole". The score stays the
// forest's pole vote, so a rule pole the forest doubted keeps a low score.
void ApplyRulePoles(const ClusterGeometry& geometry, const DetectionOptions& options,
                    const DetectionResult& result, ClusterDecision& d) {
  const std::string& mode = options.detect.rule_poles;
  if (mode == "off" || d.class_name == "pole") return;
  if (mode == "none" && d.class_index >= 0) return;
  const auto pole = std::find(result.class_names.begin(), result.class_names.end(), "pole");
  if (pole == result.class_names.end() || !IsRulePole(geometry, options.rules)) return;
  const auto model_pole = std::find(result.model_classes.begin(), result.model_classes.end(), "pole");
  d.class_name = "pole";
  d.class_index = static_cast<int>(pole - result.class_names.begin());
  d.score = d.per_class.at(static_cast<std::size_t>(model_pole - result.model_classes.begin()));
  d.by_rules = true;
}

void DecideByForest(const PointCloud& map, const DetectionOptions& options,
                    const ForestModel& model, DetectionResult& result) {
  result.model_classes = model.class_names();
  for (const auto& name : result.model_classes) {
    if (name != "none") result.class_names.push_back(name);
  }
  std::vector<std::size_t> candidates;
  std::vector<PointCloud> objects;
  for (std::size_t c = 0; c < result.segmentation.clusters.size(); ++c) {
    const Cluster& cluster = result.segmentation.clusters[c];
    if (!PassesForestFilter(cluster.geometry, options.detect)) continue;
    result.decisions[c].candidate = true;
    candidates.push_back(c);
    PointCloud object;
    object.origin = map.origin;
    object.points.reserve(cluster.indices.size());
    for (std::uint32_t i : cluster.indices) object.points.push_back(map.points[i]);
    objects.push_back(std::move(object));
  }
  LogInfo("forest: {} of {} clusters pass the filter", candidates.size(),
          result.segmentation.clusters.size());
  std::vector<double> weights(result.model_classes.size(), 1.0);
  for (const auto& [name, weight] : ParseVoteWeights(options.detect.vote_weights, nullptr)) {
    const auto c = std::find(result.model_classes.begin(), result.model_classes.end(), name);
    if (c == result.model_classes.end()) {
      throw ConfigError(fmt::format("detect.vote_weights: the model has no class '{}' (its classes: {})",
                                    name, fmt::join(result.model_classes, ", ")));
    }
    weights[static_cast<std::size_t>(c - result.model_classes.begin())] = weight;
  }
  const std::vector<ClassScores> scores = ClassifyObjects(model, objects);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    ClusterDecision& d = result.decisions[candidates[k]];
    d.per_class = scores[k].per_class;
    d.score = scores[k].score;
    std::string decided = scores[k].class_name;
    if (const int w = WeightedClass(d.per_class, weights); w >= 0) {
      decided = result.model_classes[static_cast<std::size_t>(w)];
      d.score = d.per_class[static_cast<std::size_t>(w)];
    }
    const auto it = std::find(result.class_names.begin(), result.class_names.end(), decided);
    if (it != result.class_names.end() && d.score >= options.detect.min_score) {
      d.class_name = *it;
      d.class_index = static_cast<int>(it - result.class_names.begin());
    }
    ApplyRulePoles(result.segmentation.clusters[candidates[k]].geometry, options, result, d);
  }
}

struct PlacedLandmark {
  Landmark landmark;
  std::size_t cluster = 0;  // index into the segmentation's clusters
  bool on_stem = false;     // placed on its fitted stem circle (diameter = the stem's)
};

// drop_stem_pieces: a landmark standing in the fitted stem of one with more points is a piece
// of it (simulated drive 11: two trees 0.02 m apart, one trunk's two sides; drive 3: a 1.8 m
// "pole" 0.22 m from the axis of a 0.43 m trunk).
void MarkStemPieces(const std::vector<PlacedLandmark>& placed, const DetectOptions& o,
                    std::vector<ClusterDecision>& decisions) {
  for (const PlacedLandmark& piece : placed) {
    for (const PlacedLandmark& stem : placed) {
      if (!stem.on_stem || stem.landmark.num_points <= piece.landmark.num_points) continue;
      const double apart = (piece.landmark.base.head<2>() - stem.landmark.base.head<2>()).norm();
      if (apart <= 0.5 * stem.landmark.diameter + o.stem_piece_margin_m) {
        decisions[piece.cluster].piece_of = stem.landmark.cluster_id;
        break;
      }
    }
  }
}

}  // namespace

std::vector<std::string> DetectionOptions::Check() {
  std::vector<std::string> problems;
  auto add = [&](const char* section, std::vector<std::string> found) {
    for (auto& p : found) problems.push_back(std::string(section) + "." + p);
  };
  add("outliers", CheckFields(segmentation.outliers));
  add("don", segmentation.don.Check());
  add("clustering", segmentation.clustering.Check());
  add("columns", CheckFields(segmentation.columns));
  add("stitching", CheckFields(segmentation.stitching));
  add("shafts", CheckFields(segmentation.shafts));
  add("stems", segmentation.stems.Check());
  add("geometry", CheckFields(segmentation.geometry));
  add("rules", CheckFields(rules));
  add("detect", CheckFields(detect));
  std::vector<std::string> weight_problems;
  ParseVoteWeights(detect.vote_weights, &weight_problems);
  add("detect", weight_problems);
  return problems;
}

DetectionResult DetectLandmarks(const PointCloud& map, const DetectionOptions& options,
                                const ForestModel* model) {
  const auto start = std::chrono::steady_clock::now();
  const bool forest = options.detect.method != "rules";
  if (forest && model == nullptr) throw UsageError("detect: method forest needs a model");
  DetectionResult result;
  result.method = forest ? "forest" : "rules";
  result.segmentation = Segment(map, options.segmentation);
  result.decisions.resize(result.segmentation.clusters.size());
  for (std::size_t c = 0; c < result.decisions.size(); ++c) {
    result.decisions[c].cluster_id = static_cast<int>(c) + 1;
  }
  const auto classify_start = std::chrono::steady_clock::now();
  if (forest) {
    DecideByForest(map, options, *model, result);
  } else {
    DecideByRules(options, result);
  }
  result.seconds_classify = SecondsSince(classify_start);

  result.landmarks.frame = result.candidates.frame = "map";
  result.landmarks.map_offset = result.candidates.map_offset = map.origin;
  std::vector<PlacedLandmark> placed;
  for (std::size_t c = 0; c < result.decisions.size(); ++c) {
    const ClusterDecision& d = result.decisions[c];
    if (!d.candidate && d.class_index < 0) continue;
    const ClusterGeometry& g = result.segmentation.clusters[c].geometry;
    Landmark l;
    l.class_name = d.class_name;
    l.score = d.score;
    l.centroid = g.centroid;
    l.base = g.base;
    l.height = g.height;
    l.diameter = g.diameter;
    l.num_points = g.num_points;
    l.cluster_id = d.cluster_id;
    bool on_stem = false;
    if (options.detect.stem_position) {
      if (const auto stem = StemOf(map, result.segmentation.clusters[c], options.detect)) {
        l.centroid.head<2>() = stem->centre;
        l.base.head<2>() = stem->centre;
        l.diameter = stem->diameter;
        on_stem = true;
      }
    }
    if (d.candidate) {
      result.candidates.landmarks.push_back(l);
      result.candidates.landmarks.back().id = d.cluster_id;
    }
    if (d.class_index >= 0) placed.push_back({l, c, on_stem});
  }
  if (options.detect.drop_stem_pieces) MarkStemPieces(placed, options.detect, result.decisions);
  for (const PlacedLandmark& p : placed) {
    if (result.decisions[p.cluster].piece_of != 0) continue;
    Landmark l = p.landmark;
    l.id = static_cast<int>(result.landmarks.landmarks.size()) + 1;
    result.landmarks.landmarks.push_back(l);
  }
  result.seconds_total = SecondsSince(start);
  return result;
}

}  // namespace landmarker
