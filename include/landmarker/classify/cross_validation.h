#pragma once
// K-fold cross-validation of the forest: folds are made of whole groups (one physical object,
// seen in several scans, never on both sides), stratified by class, from a seeded shuffle, so
// the figures are reproducible.

#include "landmarker/classify/forest.h"

#include <string>
#include <vector>

namespace landmarker {

struct CrossValidationResult {
  int folds = 0;                       ///< 0: a held-out test, not cross-validation
  std::vector<std::string> class_names;
  /// confusion[true][predicted] sample counts.
  std::vector<std::vector<int>> confusion;
  double accuracy = 0.0;               ///< correct / all
  double balanced_accuracy = 0.0;      ///< mean per-class recall
  std::vector<double> precision, recall, f1;  ///< per class (0 when undefined)
  std::vector<int> fold_of_sample;     ///< fold index per sample
  std::vector<ClassScores> predictions;  ///< held-out prediction per sample
};

/// Trains `folds` forests, each on all folds but one, and predicts the held-out fold. Throws
/// InputError when there are fewer groups than folds or folds < 2.
CrossValidationResult CrossValidate(const TrainingSet& set, const FeatureOptions& feature_options,
                                    const ForestOptions& options, int folds);

/// Scores a trained model on held-out labelled samples (folds = 0 in the result). Samples of a
/// class the model does not know count as errors in a row of their own class name.
CrossValidationResult EvaluateForest(const ForestModel& model, const TrainingSet& set);

/// The figures of `result` restricted to some samples (e.g. those of one sample source).
CrossValidationResult RestrictTo(const CrossValidationResult& result, const TrainingSet& set,
                                 const std::vector<std::size_t>& samples);

/// The confusion matrix with per-class precision/recall/F1 and the accuracy, as a text table.
std::string FormatCrossValidation(const CrossValidationResult& result);

}  // namespace landmarker
