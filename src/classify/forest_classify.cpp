// Per-class vote fractions from the forest; objects are described in parallel first.
#include "forest_impl.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include <algorithm>

namespace landmarker {
namespace {

ClassScores FromVotes(const std::vector<std::string>& class_names, const std::vector<double>& votes) {
  ClassScores s;
  double total = 0;
  for (double v : votes) total += v;
  s.per_class.assign(class_names.size(), 0.0);
  if (total > 0) {
    for (std::size_t c = 0; c < votes.size(); ++c) s.per_class[c] = votes[c] / total;
  }
  // Ties go to the earlier class, so the answer does not depend on anything but the votes.
  const auto best = std::max_element(s.per_class.begin(), s.per_class.end());
  const std::size_t c = static_cast<std::size_t>(best - s.per_class.begin());
  s.class_name = class_names[c];
  s.score = s.per_class[c];
  return s;
}

}  // namespace

std::vector<ClassScores> ClassifyFeatures(const ForestModel& model,
                                          const std::vector<std::vector<float>>& features) {
  if (!model.trained()) throw Error(ErrorKind::kRuntime, "the forest model is not trained");
  const std::vector<std::string>& names = model.class_names();
  std::vector<ClassScores> out;
  if (features.empty()) return out;
  const std::size_t dims = FeatureCount();
  cv::Mat samples(static_cast<int>(features.size()), static_cast<int>(dims), CV_32F);
  for (std::size_t i = 0; i < features.size(); ++i) {
    if (features[i].size() != dims) {
      throw Error(ErrorKind::kRuntime, fmt::format("feature vector {} has {} values, expected {}", i,
                                                   features[i].size(), dims));
    }
    std::copy(features[i].begin(), features[i].end(), samples.ptr<float>(static_cast<int>(i)));
  }
  cv::Mat votes;
  model.impl().forest->getVotes(samples, votes, 0);
  // Row 0 holds the class label of each column; a class absent from training has no column.
  std::vector<int> column_class(static_cast<std::size_t>(votes.cols), -1);
  for (int j = 0; j < votes.cols; ++j) {
    const int label = votes.at<int>(0, j);
    if (label >= 0 && static_cast<std::size_t>(label) < names.size()) column_class[static_cast<std::size_t>(j)] = label;
  }
  out.reserve(features.size());
  for (std::size_t i = 0; i < features.size(); ++i) {
    std::vector<double> v(names.size(), 0.0);
    for (int j = 0; j < votes.cols; ++j) {
      const int c = column_class[static_cast<std::size_t>(j)];
      if (c >= 0) v[static_cast<std::size_t>(c)] += votes.at<int>(static_cast<int>(i) + 1, j);
    }
    out.push_back(FromVotes(names, v));
  }
  return out;
}

ClassScores ClassifyFeatures(const ForestModel& model, const std::vector<float>& features) {
  return ClassifyFeatures(model, std::vector<std::vector<float>>{features}).front();
}

std::vector<ClassScores> ClassifyObjects(const ForestModel& model,
                                         const std::vector<PointCloud>& objects) {
  const std::vector<std::vector<float>> features = ComputeObjectFeatures(objects, model.feature_options());
  std::vector<ClassScores> scores = ClassifyFeatures(model, features);
  const auto& names = model.class_names();
  const auto none = std::find(names.begin(), names.end(), "none");
  const std::size_t valid_index = EsfValidFeatureIndex();
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (none == names.end() || features[i][valid_index] > 0.5f) continue;
    // Too few distinct points to describe: "none" with certainty.
    ClassScores s;
    s.per_class.assign(names.size(), 0.0);
    s.per_class[static_cast<std::size_t>(none - names.begin())] = 1.0;
    s.class_name = "none";
    s.score = 1.0;
    scores[i] = s;
  }
  return scores;
}

}  // namespace landmarker
