#include "landmarker/classify/cross_validation.h"

#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <random>

namespace landmarker {
namespace {

// Fold per sample: groups take the majority class of their samples, are shuffled per class with
// the seed and dealt round-robin (one counter across classes keeps the folds equally sized).
std::vector<int> AssignFolds(const TrainingSet& set, int folds, std::uint64_t seed) {
  const std::size_t n = set.labels.size();
  std::map<std::string, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < n; ++i) {
    members[set.groups.empty() ? fmt::format("#{}", i) : set.groups[i]].push_back(i);
  }
  if (members.size() < static_cast<std::size_t>(folds)) {
    throw InputError("training samples", fmt::format("{} groups of samples cannot fill {} folds",
                                                     members.size(), folds));
  }
  std::vector<std::vector<const std::vector<std::size_t>*>> by_class(set.class_names.size());
  for (const auto& [name, idx] : members) {
    std::vector<int> count(set.class_names.size(), 0);
    for (std::size_t i : idx) ++count[static_cast<std::size_t>(set.labels[i])];
    const std::size_t c = static_cast<std::size_t>(std::max_element(count.begin(), count.end()) - count.begin());
    by_class[c].push_back(&idx);
  }
  std::mt19937_64 rng(seed);
  std::vector<int> fold(n, 0);
  std::size_t next = 0;
  for (auto& groups : by_class) {
    for (std::size_t i = groups.size(); i > 1; --i) std::swap(groups[i - 1], groups[rng() % i]);
    for (const auto* idx : groups) {
      for (std::size_t i : *idx) fold[i] = static_cast<int>(next % static_cast<std::size_t>(folds));
      ++next;
    }
  }
  return fold;
}

// Confusion matrix and per-class figures from r.predictions against set.labels.
void ComputeMetrics(const TrainingSet& set, CrossValidationResult& r) {
  const std::size_t n = set.labels.size();
  const std::size_t k = set.class_names.size();
  r.confusion.assign(k, std::vector<int>(k, 0));
  std::size_t correct = 0, counted = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& names = set.class_names;
    const auto it = std::find(names.begin(), names.end(), r.predictions[i].class_name);
    if (it == names.end()) continue;  // fold skipped
    const std::size_t p = static_cast<std::size_t>(it - names.begin());
    const std::size_t t = static_cast<std::size_t>(set.labels[i]);
    ++r.confusion[t][p];
    ++counted;
    if (p == t) ++correct;
  }
  r.accuracy = counted ? static_cast<double>(correct) / static_cast<double>(counted) : 0.0;
  r.precision.assign(k, 0.0);
  r.recall.assign(k, 0.0);
  r.f1.assign(k, 0.0);
  double recall_sum = 0;
  int present = 0;  // classes with samples: the balanced accuracy averages their recalls
  for (std::size_t c = 0; c < k; ++c) {
    int tp = r.confusion[c][c], actual = 0, predicted = 0;
    for (std::size_t j = 0; j < k; ++j) {
      actual += r.confusion[c][j];
      predicted += r.confusion[j][c];
    }
    r.precision[c] = predicted ? static_cast<double>(tp) / predicted : 0.0;
    r.recall[c] = actual ? static_cast<double>(tp) / actual : 0.0;
    const double pr = r.precision[c] + r.recall[c];
    r.f1[c] = pr > 0 ? 2 * r.precision[c] * r.recall[c] / pr : 0.0;
    if (actual > 0) {
      recall_sum += r.recall[c];
      ++present;
    }
  }
  r.balanced_accuracy = present ? recall_sum / present : 0.0;
}

}  // namespace

CrossValidationResult CrossValidate(const TrainingSet& set, const FeatureOptions& feature_options,
                                    const ForestOptions& options, int folds) {
  if (folds < 2) throw InputError("--cv", "cross-validation needs at least 2 folds");
  const std::size_t n = set.labels.size();
  const std::size_t k = set.class_names.size();
  CrossValidationResult r;
  r.folds = folds;
  r.class_names = set.class_names;
  r.fold_of_sample = AssignFolds(set, folds, static_cast<std::uint64_t>(options.seed) ^ 0x5EEDull);
  r.predictions.resize(n);
  for (int f = 0; f < folds; ++f) {
    ThrowIfCancelled();
    TrainingSet train;
    train.class_names = set.class_names;
    std::vector<std::size_t> held_out;
    for (std::size_t i = 0; i < n; ++i) {
      if (r.fold_of_sample[i] == f) {
        held_out.push_back(i);
      } else {
        train.features.push_back(set.features[i]);
        train.labels.push_back(set.labels[i]);
      }
    }
    // A class missing from this fold's training part would make TrainForest refuse: keep the
    // class list and drop only empty classes from training, mapping the votes back.
    std::vector<int> count(k, 0);
    for (int l : train.labels) ++count[static_cast<std::size_t>(l)];
    TrainingSet compact;
    std::vector<int> to_compact(k, -1);
    std::vector<std::size_t> to_full;
    for (std::size_t c = 0; c < k; ++c) {
      if (count[c] == 0) continue;
      to_compact[c] = static_cast<int>(compact.class_names.size());
      to_full.push_back(c);
      compact.class_names.push_back(set.class_names[c]);
    }
    compact.features = std::move(train.features);
    for (int l : train.labels) compact.labels.push_back(to_compact[static_cast<std::size_t>(l)]);
    if (compact.class_names.size() < 2 || held_out.empty()) {
      LogWarn("cross-validation fold {} skipped: too few classes or samples", f + 1);
      continue;
    }
    const ForestModel model = TrainForest(compact, feature_options, options);
    std::vector<std::vector<float>> rows;
    for (std::size_t i : held_out) rows.push_back(set.features[i]);
    const std::vector<ClassScores> scores = ClassifyFeatures(model, rows);
    for (std::size_t j = 0; j < held_out.size(); ++j) {
      ClassScores s;
      s.per_class.assign(k, 0.0);
      for (std::size_t c = 0; c < to_full.size(); ++c) s.per_class[to_full[c]] = scores[j].per_class[c];
      s.class_name = scores[j].class_name;
      s.score = scores[j].score;
      r.predictions[held_out[j]] = s;
    }
    LogInfo("cross-validation fold {}/{}: {} held out", f + 1, folds, held_out.size());
  }

  ComputeMetrics(set, r);
  return r;
}

CrossValidationResult EvaluateForest(const ForestModel& model, const TrainingSet& set) {
  // Rows are the test set's classes; a model class absent from it gets an empty row.
  TrainingSet named = set;
  for (const std::string& name : model.class_names()) {
    if (std::find(named.class_names.begin(), named.class_names.end(), name) == named.class_names.end()) {
      named.class_names.push_back(name);
    }
  }
  CrossValidationResult r;
  r.class_names = named.class_names;
  const std::vector<ClassScores> scores = ClassifyFeatures(model, set.features);
  for (const ClassScores& s : scores) {
    ClassScores mapped;
    mapped.class_name = s.class_name;
    mapped.score = s.score;
    mapped.per_class.assign(named.class_names.size(), 0.0);
    for (std::size_t c = 0; c < model.class_names().size(); ++c) {
      const auto it = std::find(named.class_names.begin(), named.class_names.end(), model.class_names()[c]);
      mapped.per_class[static_cast<std::size_t>(it - named.class_names.begin())] = s.per_class[c];
    }
    r.predictions.push_back(std::move(mapped));
  }
  ComputeMetrics(named, r);
  return r;
}

CrossValidationResult RestrictTo(const CrossValidationResult& result, const TrainingSet& set,
                                 const std::vector<std::size_t>& samples) {
  TrainingSet subset;
  subset.class_names = result.class_names;
  CrossValidationResult r;
  r.folds = result.folds;
  r.class_names = result.class_names;
  for (std::size_t i : samples) {
    const auto it = std::find(r.class_names.begin(), r.class_names.end(),
                              set.class_names[static_cast<std::size_t>(set.labels[i])]);
    subset.labels.push_back(static_cast<int>(it - r.class_names.begin()));
    r.predictions.push_back(result.predictions[i]);
    if (!result.fold_of_sample.empty()) r.fold_of_sample.push_back(result.fold_of_sample[i]);
  }
  ComputeMetrics(subset, r);
  return r;
}

std::string FormatCrossValidation(const CrossValidationResult& r) {
  std::size_t width = 9;
  for (const auto& name : r.class_names) width = std::max(width, name.size() + 2);
  std::string text =
      r.folds > 0
          ? fmt::format("{}-fold cross-validation (rows: true class, columns: predicted)\n", r.folds)
          : "held-out test (rows: true class, columns: predicted)\n";
  text += fmt::format("{:<{}}", "", width);
  for (const auto& name : r.class_names) text += fmt::format("{:>{}}", name, width);
  text += fmt::format("{:>11}{:>11}{:>11}\n", "precision", "recall", "F1");
  for (std::size_t t = 0; t < r.class_names.size(); ++t) {
    text += fmt::format("{:<{}}", r.class_names[t], width);
    for (int v : r.confusion[t]) text += fmt::format("{:>{}}", v, width);
    text += fmt::format("{:>11.3f}{:>11.3f}{:>11.3f}\n", r.precision[t], r.recall[t], r.f1[t]);
  }
  text += fmt::format("accuracy {:.3f}, balanced accuracy {:.3f}\n", r.accuracy, r.balanced_accuracy);
  return text;
}

}  // namespace landmarker
