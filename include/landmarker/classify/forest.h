#pragma once
// The landmark classifier: a random forest (OpenCV RTrees) over a fixed feature layout, stored
// with its class names and that layout so a model for other features is refused on load. The
// class list comes from the model file: adding a class is labelled samples + retraining.
//
// Model file: one OpenCV FileStorage YAML file (`.yml`, or `.yml.gz` compressed; both readable
// with cv::FileStorage) holding `format`, `feature_layout`, `class_names`, `feature_options`
// (the ESF settings the features must be computed with), `forest_options`, `training` (sample
// counts, sources, cross-validation figures, the effective configuration as a list of string
// pieces, since FileStorage writes no string over 4096 characters; older models hold it as one
// string) and `forest` (the RTrees node as cv::ml::RTrees::write produces it).

#include "landmarker/config/fields.h"
#include "landmarker/core/point_cloud.h"
#include "landmarker/features/object_features.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace landmarker {

/// Random forest hyper-parameters (OpenCV's defaults, depth 5 and 50 trees, are far too small
/// for ~670 features, so every one is explicit here).
struct ForestOptions {
  /// Trees in the forest [count]; more = smoother scores, larger model file. 100 trees left
  /// held-out simulated pole F1 at 0.94 and moved it by about 0.01 with the training seed; 200
  /// gave 0.958 (as 300 did) in a 1.9 MB model (300: 2.8 MB, over the repository's file limit).
  int trees = 200;
  /// Maximum depth of a tree [levels].
  int max_depth = 20;
  /// A node with fewer training samples is not split [count]. 4 keeps the shipped model (with
  /// the varied-street drives) under the repository's 2 MiB file limit at 2.03 MB; with 2 the
  /// model without seq 07 alone took 2.06 MB. Held-out and real-scan figures moved within what
  /// retraining moves.
  int min_sample_count = 4;
  /// Features tried per split [count]; 0 = sqrt(feature count). OpenCV's sqrt (26 of 673)
  /// rarely offers a split the few metric features among the 640 ESF bins; 160 gave held-out
  /// simulated pole F1 0.91 -> 0.93 and tree F1 0.84 -> 0.92 (80: 0.92 / 0.89, 320: worse
  /// on the held-out samples).
  int active_vars = 160;
  /// Weight samples by 1 / class frequency so rare classes (poles) are not outvoted.
  bool balance_classes = true;
  /// Seed of the training (sample order and OpenCV's RNG); same data + seed = same model.
  std::int64_t seed = 1;

  void Visit(FieldVisitor& v) {
    v.Field("trees", trees,
            "trees in the forest [count]; more gives smoother scores and a larger model file",
            Bounds{1, 10000});
    v.Field("max_depth", max_depth,
            "maximum tree depth [levels]; OpenCV's default 5 underfits ~670 features",
            Bounds{1, 64});
    v.Field("min_sample_count", min_sample_count,
            "nodes with fewer training samples are not split [count]; raise it to shrink the "
            "model and smooth scores",
            Bounds{1, 1e6});
    v.Field("active_vars", active_vars, "features tried per split [count]; 0 = sqrt(count)",
            Bounds{0, 1e6});
    v.Field("balance_classes", balance_classes,
            "weight samples by 1/class frequency so rare classes are not outvoted");
    v.Field("seed", seed, "training seed (sample order and OpenCV RNG)", Bounds{0, 9.2e18});
  }
};

/// Labelled feature vectors to train on.
struct TrainingSet {
  std::vector<std::string> class_names;      ///< index = label
  std::vector<std::vector<float>> features;  ///< one row per sample, FeatureCount() long
  std::vector<int> labels;                   ///< index into class_names per sample
  /// Cross-validation group per sample: samples of one physical object share a group so they
  /// never sit on both sides of a fold. Empty = every sample its own group.
  std::vector<std::string> groups;
};

/// What a model remembers about its training.
struct TrainingInfo {
  std::string created_by;              ///< "landmarker 0.1.0"
  std::vector<int> samples_per_class;  ///< per class_names
  std::vector<std::string> sources;    ///< sample specs used
  int cv_folds = 0;                    ///< 0: not cross-validated
  double cv_accuracy = 0.0;
  std::vector<double> cv_f1;           ///< per class
  std::string config_yaml;             ///< effective configuration of the training run
};

/// Result for one object: the winning class and the vote fraction of every class.
struct ClassScores {
  std::string class_name;            ///< the class with the most votes
  double score = 0.0;                ///< its vote fraction in [0, 1]
  std::vector<double> per_class;     ///< vote fraction per ForestModel::class_names()
};

class ForestModel {
 public:
  ForestModel();
  ~ForestModel();
  ForestModel(ForestModel&&) noexcept;
  ForestModel& operator=(ForestModel&&) noexcept;

  const std::vector<std::string>& class_names() const;
  /// Identifier of the feature layout the model was trained with (e.g. "esf640+eigen7+geom6/v1").
  const std::string& feature_layout() const;
  /// The feature settings objects must be described with for this model.
  const FeatureOptions& feature_options() const;
  const ForestOptions& forest_options() const;
  const TrainingInfo& training_info() const;
  TrainingInfo& training_info();
  /// True once trained or loaded.
  bool trained() const;

  struct Impl;
  Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Trains a forest on `set` (features computed with `feature_options`). Deterministic for a
/// given set and options. Throws InputError("training samples", ...) when a class has no
/// samples, fewer than two classes are given, or rows have the wrong length.
ForestModel TrainForest(const TrainingSet& set, const FeatureOptions& feature_options,
                        const ForestOptions& options = {});

/// Writes the model atomically (".gz" suffix: compressed); throws IoError on failure.
void SaveForestModel(const ForestModel& model, const std::filesystem::path& path);

/// Loads a model; throws InputError naming the file if it is unreadable, not a model, or was
/// trained with a different feature layout than this build computes.
ForestModel LoadForestModel(const std::filesystem::path& path);

/// The shipped model: $LANDMARKER_MODEL if set, else config/models/default.yml.gz of the source
/// tree (or beside the executable: ../share/landmarker/models/, ../config/models/).
std::filesystem::path DefaultForestModelPath();

/// Scores of one feature vector (FeatureCount() long).
ClassScores ClassifyFeatures(const ForestModel& model, const std::vector<float>& features);
/// Scores of many feature vectors at once.
std::vector<ClassScores> ClassifyFeatures(const ForestModel& model,
                                          const std::vector<std::vector<float>>& features);

/// Classifies clouds that are one object each (parallel, deterministic). Objects too small to
/// describe (fewer than 3 distinct points) get the class "none" when the model has it.
std::vector<ClassScores> ClassifyObjects(const ForestModel& model,
                                         const std::vector<PointCloud>& objects);

}  // namespace landmarker
