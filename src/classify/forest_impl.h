#pragma once
// What a ForestModel holds (private to the classify module: OpenCV stays out of public headers).

#include "landmarker/classify/forest.h"

#include <opencv2/ml.hpp>

namespace landmarker {

struct ForestModel::Impl {
  cv::Ptr<cv::ml::RTrees> forest;
  std::vector<std::string> class_names;
  std::string feature_layout;
  FeatureOptions feature_options;
  ForestOptions forest_options;
  TrainingInfo training;
};

/// Format tag written into every model file.
inline constexpr const char* kForestModelFormat = "landmarker-forest";
inline constexpr int kForestModelFormatVersion = 1;

}  // namespace landmarker
