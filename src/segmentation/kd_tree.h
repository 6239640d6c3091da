#pragma once
// A static 3-D kd-tree (private to segmentation) for k-nearest-neighbour queries that count
// duplicates with their multiplicity. Identical points are merged into one weighted point while
// building (a node whose points are all equal becomes a leaf of one point), and pruning uses a
// strict comparison, so clouds with many repeated points stay fast.

#include <Eigen/Core>

#include <cstdint>
#include <utility>
#include <vector>

namespace landmarker::seg {

class KdTree {
 public:
  explicit KdTree(const std::vector<Eigen::Vector3f>& points);

  /// A neighbour: squared distance and weight.
  using Neighbour = std::pair<float, std::uint32_t>;
  /// The nearest points to `query` whose weights add up to at least `k` (fewer if the tree holds
  /// less), ascending by distance. `heap` is scratch space reused between calls.
  void Nearest(const Eigen::Vector3f& query, std::uint64_t k, std::vector<Neighbour>& heap) const;

  /// The distinct points in tree order (queries in this order are cache friendly).
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  /// For each input point, its position in points().
  const std::vector<std::uint32_t>& position_of_input() const { return position_of_input_; }

 private:
  struct Node {
    std::uint32_t begin = 0, end = 0;
    std::int32_t left = -1, right = -1;  ///< children; -1 for a leaf
    int axis = 0;
    float split = 0.0f;
    bool uniform = false;  ///< leaf whose points are all equal (merged into one)
  };
  std::int32_t Build(std::uint32_t begin, std::uint32_t end, int depth);
  void Search(std::int32_t node, const Eigen::Vector3f& q, std::uint64_t k,
              std::vector<Neighbour>& heap, std::uint64_t& total) const;

  std::vector<Eigen::Vector3f> points_;
  std::vector<std::uint32_t> weight_;
  std::vector<std::uint32_t> position_of_input_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;                      ///< only while building
  const std::vector<Eigen::Vector3f>* source_ = nullptr;  ///< only while building
};

}  // namespace landmarker::seg
