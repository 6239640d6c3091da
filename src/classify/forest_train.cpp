// Training a forest with OpenCV RTrees, deterministically: the sample order is a seeded
// permutation and OpenCV's own RNG is reset, so the same set and options give the same trees.
#include "forest_impl.h"

#include "landmarker/core/error.h"
#include "landmarker/core/version.h"

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include <algorithm>
#include <numeric>
#include <random>

namespace landmarker {

ForestModel TrainForest(const TrainingSet& set, const FeatureOptions& feature_options,
                        const ForestOptions& options) {
  const std::size_t n = set.features.size();
  const std::size_t k = set.class_names.size();
  const std::size_t dims = FeatureCount();
  if (k < 2) throw InputError("training samples", "need at least two classes");
  if (set.labels.size() != n) throw InputError("training samples", "labels and features differ in count");
  std::vector<int> per_class(k, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (set.features[i].size() != dims) {
      throw InputError("training samples", fmt::format("sample {} has {} features, the layout {} has {}",
                                                       i, set.features[i].size(), FeatureLayout(), dims));
    }
    if (set.labels[i] < 0 || static_cast<std::size_t>(set.labels[i]) >= k) {
      throw InputError("training samples", fmt::format("sample {} has an unknown class", i));
    }
    ++per_class[static_cast<std::size_t>(set.labels[i])];
  }
  for (std::size_t c = 0; c < k; ++c) {
    if (per_class[c] == 0) {
      throw InputError("training samples", fmt::format("class '{}' has no samples", set.class_names[c]));
    }
  }

  // Seeded sample order: RTrees' bootstrap draws positions, so the order is what the seed varies.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(static_cast<std::uint64_t>(options.seed));
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng() % i]);

  cv::Mat samples(static_cast<int>(n), static_cast<int>(dims), CV_32F);
  cv::Mat responses(static_cast<int>(n), 1, CV_32S);
  cv::Mat weights(static_cast<int>(n), 1, CV_32F);
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t i = order[r];
    std::copy(set.features[i].begin(), set.features[i].end(), samples.ptr<float>(static_cast<int>(r)));
    const int label = set.labels[i];
    responses.at<int>(static_cast<int>(r)) = label;
    weights.at<float>(static_cast<int>(r)) =
        options.balance_classes
            ? static_cast<float>(static_cast<double>(n) / (static_cast<double>(k) * per_class[static_cast<std::size_t>(label)]))
            : 1.0f;
  }
  cv::Mat var_type(static_cast<int>(dims) + 1, 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  var_type.at<uchar>(static_cast<int>(dims)) = cv::ml::VAR_CATEGORICAL;
  const cv::Ptr<cv::ml::TrainData> data = cv::ml::TrainData::create(
      samples, cv::ml::ROW_SAMPLE, responses, cv::noArray(), cv::noArray(), weights, var_type);

  ForestModel model;
  ForestModel::Impl& m = model.impl();
  m.forest = cv::ml::RTrees::create();
  m.forest->setMaxDepth(options.max_depth);
  m.forest->setMinSampleCount(options.min_sample_count);
  m.forest->setRegressionAccuracy(0.0f);
  m.forest->setUseSurrogates(false);
  m.forest->setMaxCategories(static_cast<int>(std::max<std::size_t>(k, 2)));
  m.forest->setCVFolds(0);
  m.forest->setCalculateVarImportance(false);
  m.forest->setActiveVarCount(options.active_vars);
  m.forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, options.trees, 0.0));
  cv::theRNG().state = static_cast<std::uint64_t>(options.seed) | 1u;
  try {
    if (!m.forest->train(data)) throw Error(ErrorKind::kRuntime, "random forest training failed");
  } catch (const cv::Exception& e) {
    throw Error(ErrorKind::kRuntime, fmt::format("random forest training failed: {}", e.msg));
  }
  m.class_names = set.class_names;
  m.feature_layout = FeatureLayout();
  m.feature_options = feature_options;
  m.forest_options = options;
  m.training.created_by = "landmarker " + VersionString();
  m.training.samples_per_class = per_class;
  return model;
}

}  // namespace landmarker
