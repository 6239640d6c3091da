#pragma once
// The landmark classifier: a random forest (OpenCV RTrees) over a fixed feature layout, stored
// with its class names and that layout so a model for other features is refused on load. The
// class list comes from the model file: adding a class is labelled samples + retraining.

#include "landmarker/core/point_cloud.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace landmarker {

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

  struct Impl;
  Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Loads a model; throws InputError naming the file if it is unreadable, not a model, or was
/// trained with a different feature layout than this build computes.
ForestModel LoadForestModel(const std::filesystem::path& path);

/// Classifies clouds that are one object each (parallel, deterministic). Objects too small to
/// describe (fewer than 3 distinct points) get the class "none" when the model has it.
std::vector<ClassScores> ClassifyObjects(const ForestModel& model,
                                         const std::vector<PointCloud>& objects);

}  // namespace landmarker
