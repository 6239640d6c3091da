#include "landmarker/pipeline/evaluation.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

namespace landmarker {
namespace {

using nlohmann::json;

struct Item {
  int id = 0;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double height = 0.0;
};

double Median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid)));
}

void Finish(ClassEvaluation& e, const std::vector<double>& xy_errors,
            const std::vector<double>& height_errors) {
  const int tp = e.true_positives;
  e.precision = tp + e.false_positives > 0 ? static_cast<double>(tp) / (tp + e.false_positives) : 0.0;
  e.recall = tp + e.false_negatives > 0 ? static_cast<double>(tp) / (tp + e.false_negatives) : 0.0;
  e.f1 = e.precision + e.recall > 0 ? 2 * e.precision * e.recall / (e.precision + e.recall) : 0.0;
  e.median_xy_error = Median(xy_errors);
  e.median_height_error = Median(height_errors);
}

/// Greedy one-to-one matching: all pairs within max_distance, closest first.
std::vector<std::tuple<double, std::size_t, std::size_t>> MatchGreedy(
    const std::vector<Item>& detections, const std::vector<Item>& truth, double max_distance) {
  // Ground truth in a grid of cells max_distance wide: each detection looks at 3 x 3 cells.
  const double cell = std::max(max_distance, 1e-6);
  auto key = [&](const Eigen::Vector2d& xy, int dx, int dy) {
    return std::make_pair(static_cast<std::int64_t>(std::floor(xy.x() / cell)) + dx,
                          static_cast<std::int64_t>(std::floor(xy.y() / cell)) + dy);
  };
  std::multimap<std::pair<std::int64_t, std::int64_t>, std::size_t> grid;
  for (std::size_t g = 0; g < truth.size(); ++g) grid.emplace(key(truth[g].xy, 0, 0), g);
  std::vector<std::tuple<double, int, int, std::size_t, std::size_t>> pairs;
  for (std::size_t d = 0; d < detections.size(); ++d) {
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        auto [first, last] = grid.equal_range(key(detections[d].xy, dx, dy));
        for (auto it = first; it != last; ++it) {
          const double dist = (detections[d].xy - truth[it->second].xy).norm();
          if (dist <= max_distance) {
            pairs.emplace_back(dist, detections[d].id, truth[it->second].id, d, it->second);
          }
        }
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> used_d(detections.size(), false), used_g(truth.size(), false);
  std::vector<std::tuple<double, std::size_t, std::size_t>> matches;
  for (const auto& [dist, id_d, id_g, d, g] : pairs) {
    if (used_d[d] || used_g[g]) continue;
    used_d[d] = used_g[g] = true;
    matches.emplace_back(dist, d, g);
  }
  return matches;
}

json ClassJson(const ClassEvaluation& e) {
  auto number = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"class", e.class_name},
          {"tp", e.true_positives},
          {"fp", e.false_positives},
          {"fn", e.false_negatives},
          {"precision", e.precision},
          {"recall", e.recall},
          {"f1", e.f1},
          {"median_xy_error", number(e.median_xy_error)},
          {"median_height_error", number(e.median_height_error)}};
}

}  // namespace

EvaluationReport EvaluateLandmarks(const LandmarkSet& detections, const LandmarkSet& ground_truth,
                                   const EvaluationOptions& options) {
  return EvaluateLandmarks(std::vector<EvaluationPair>{{detections, ground_truth}}, options);
}

EvaluationReport EvaluateLandmarks(const std::vector<EvaluationPair>& pairs,
                                   const EvaluationOptions& options) {
  auto alias = [&](const std::string& name) {
    for (const auto& [from, to] : options.aliases) {
      if (from == name) return to;
    }
    return name;
  };
  auto in_range = [&](const Eigen::Vector3d& c) {
    return options.range <= 0.0 || (c.head<2>() - options.center).norm() <= options.range;
  };
  std::vector<std::string> classes = options.classes;
  if (classes.empty()) {
    std::set<std::string> all;
    for (const auto& pair : pairs) {
      for (const auto& l : pair.detections.landmarks) all.insert(alias(l.class_name));
      for (const auto& l : pair.ground_truth.landmarks) all.insert(alias(l.class_name));
    }
    classes.assign(all.begin(), all.end());
  }
  std::erase(classes, std::string(kIgnoreClass));

  // Per class, per pair: (detections, ground truth); per pair: the don't-care positions.
  using Items = std::pair<std::vector<Item>, std::vector<Item>>;
  std::map<std::string, std::vector<Items>> by_class;
  for (const auto& c : classes) by_class[c].resize(pairs.size());
  std::vector<std::vector<Eigen::Vector2d>> dont_care(pairs.size());
  EvaluationReport report;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    auto collect = [&](const LandmarkSet& set, bool truth, int& considered) {
      for (const auto& l : set.landmarks) {
        if (!in_range(l.centroid)) continue;
        const std::string name = alias(l.class_name);
        if (truth && name == kIgnoreClass) {
          dont_care[p].push_back(l.centroid.head<2>());
          continue;
        }
        auto it = by_class.find(name);
        if (it == by_class.end()) continue;
        ++considered;
        (truth ? it->second[p].second : it->second[p].first).push_back({l.id, l.centroid.head<2>(), l.height});
      }
    };
    collect(pairs[p].detections, false, report.detections_considered);
    collect(pairs[p].ground_truth, true, report.ground_truth_considered);
  }
  auto on_dont_care = [&](std::size_t p, const Eigen::Vector2d& xy) {
    return std::any_of(dont_care[p].begin(), dont_care[p].end(), [&](const Eigen::Vector2d& c) {
      return (c - xy).norm() <= options.max_distance;
    });
  };

  report.overall.class_name = "all";
  std::vector<double> all_xy, all_height;
  for (const auto& name : classes) {
    ClassEvaluation e;
    e.class_name = name;
    std::vector<double> xy_errors, height_errors;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const auto& [dets, truth] = by_class[name][p];
      std::vector<char> matched(dets.size(), 0);
      for (const auto& [dist, d, g] : MatchGreedy(dets, truth, options.max_distance)) {
        matched[d] = 1;
        ++e.true_positives;
        xy_errors.push_back(dist);
        if (dets[d].height > 0 && truth[g].height > 0) {
          height_errors.push_back(std::abs(dets[d].height - truth[g].height));
        }
        report.matches.push_back({name, static_cast<int>(p), dets[d].id, truth[g].id, dist});
      }
      for (std::size_t d = 0; d < dets.size(); ++d) {
        if (matched[d]) continue;
        if (on_dont_care(p, dets[d].xy)) {
          ++report.detections_ignored;
        } else {
          ++e.false_positives;
        }
      }
      e.false_negatives += static_cast<int>(truth.size());
    }
    e.false_negatives -= e.true_positives;
    Finish(e, xy_errors, height_errors);
    report.overall.true_positives += e.true_positives;
    report.overall.false_positives += e.false_positives;
    report.overall.false_negatives += e.false_negatives;
    all_xy.insert(all_xy.end(), xy_errors.begin(), xy_errors.end());
    all_height.insert(all_height.end(), height_errors.begin(), height_errors.end());
    report.classes.push_back(e);
  }
  Finish(report.overall, all_xy, all_height);
  return report;
}

std::string FormatEvaluationTable(const EvaluationReport& report) {
  auto metres = [](double x) { return std::isfinite(x) ? fmt::format("{:.3f}", x) : std::string("-"); };
  std::string text = fmt::format("{:<12} {:>5} {:>5} {:>5} {:>9} {:>7} {:>6} {:>9} {:>9}\n", "class",
                                 "tp", "fp", "fn", "precision", "recall", "f1", "xy_err_m",
                                 "h_err_m");
  auto row = [&](const ClassEvaluation& e) {
    text += fmt::format("{:<12} {:>5} {:>5} {:>5} {:>9.3f} {:>7.3f} {:>6.3f} {:>9} {:>9}\n",
                        e.class_name, e.true_positives, e.false_positives, e.false_negatives,
                        e.precision, e.recall, e.f1, metres(e.median_xy_error),
                        metres(e.median_height_error));
  };
  for (const auto& e : report.classes) row(e);
  if (report.classes.size() != 1) row(report.overall);
  return text;
}

std::string EvaluationToJson(const EvaluationReport& report, const EvaluationOptions& options) {
  nlohmann::json classes = nlohmann::json::array();
  for (const auto& e : report.classes) classes.push_back(ClassJson(e));
  nlohmann::json matches = nlohmann::json::array();
  for (const auto& m : report.matches) {
    matches.push_back({{"class", m.class_name},
                       {"pair", m.pair},
                       {"detection_id", m.detection_id},
                       {"ground_truth_id", m.ground_truth_id},
                       {"xy_distance", m.xy_distance}});
  }
  nlohmann::json root = {{"max_distance", options.max_distance},
                         {"range", options.range},
                         {"center", {options.center.x(), options.center.y()}},
                         {"detections_considered", report.detections_considered},
                         {"ground_truth_considered", report.ground_truth_considered},
                         {"detections_ignored", report.detections_ignored},
                         {"classes", classes},
                         {"overall", ClassJson(report.overall)},
                         {"matches", matches}};
  return root.dump(1) + "\n";
}

}  // namespace landmarker
