// Thinned copies of training objects: the same object as a sparser sensor would see it.
#include "landmarker/classify/training_samples.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace landmarker {

std::vector<LabelledObject> ThinnedCopies(const std::vector<LabelledObject>& objects,
                                          const SampleOptions& options, std::uint64_t seed) {
  std::vector<LabelledObject> copies;
  if (options.thinned_copies <= 0) return copies;
  const std::size_t min_points = static_cast<std::size_t>(std::max(3, options.thinned_min_points));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> keep_share(options.thinned_min_keep, 1.0);
  std::vector<std::size_t> order;
  for (const LabelledObject& object : objects) {
    const std::size_t n = object.cloud.size();
    if (n < 2 * min_points) continue;
    for (int k = 0; k < options.thinned_copies; ++k) {
      const std::size_t keep =
          std::max(min_points, static_cast<std::size_t>(keep_share(rng) * static_cast<double>(n)));
      order.resize(n);
      std::iota(order.begin(), order.end(), std::size_t{0});
      // A partial Fisher-Yates shuffle with our own generator (std::shuffle's algorithm is
      // not fixed by the standard), then the kept points in their original order.
      for (std::size_t i = 0; i < keep; ++i) {
        const std::size_t j = i + static_cast<std::size_t>(rng() % (n - i));
        std::swap(order[i], order[j]);
      }
      std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep));
      LabelledObject copy;
      copy.class_name = object.class_name;
      copy.group = object.group;
      copy.source = fmt::format("{} (thinned {}: {} of {} points)", object.source, k + 1, keep, n);
      copy.cloud.origin = object.cloud.origin;
      copy.cloud.points.reserve(keep);
      for (std::size_t i = 0; i < keep; ++i) copy.cloud.points.push_back(object.cloud.points[order[i]]);
      copies.push_back(std::move(copy));
    }
  }
  return copies;
}

}  // namespace landmarker
