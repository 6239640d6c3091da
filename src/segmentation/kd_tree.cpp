#include "kd_tree.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace landmarker::seg {
namespace {

constexpr std::uint32_t kLeafSize = 12;

}  // namespace

KdTree::KdTree(const std::vector<Eigen::Vector3f>& points) {
  // Build on an index permutation of the input, then lay the points out in tree order, each
  // uniform leaf (all points equal) as one point weighted by its size.
  const auto n = static_cast<std::uint32_t>(points.size());
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  source_ = &points;
  nodes_.reserve(2 * points.size() / kLeafSize + 2);
  if (n > 0) Build(0, n, 0);
  std::vector<std::uint32_t> compact(n + 1, 0);  // old position -> new position
  points_.reserve(n);
  weight_.reserve(n);
  position_of_input_.resize(n);
  std::uint32_t next = 0;
  for (const Node& node : nodes_) {
    if (node.left >= 0) continue;  // leaves come in order of their ranges (pre-order build)
    for (std::uint32_t i = node.begin; i < node.end; ++i) {
      if (!node.uniform || i == node.begin) {
        points_.push_back(points[order_[i]]);
        weight_.push_back(node.uniform ? node.end - node.begin : 1u);
        ++next;
      }
      compact[i] = next - 1;
      position_of_input_[order_[i]] = next - 1;
    }
  }
  compact[n] = next;
  for (Node& node : nodes_) {
    const std::uint32_t last = compact[node.end - 1];
    node.begin = compact[node.begin];
    node.end = last + 1;
  }
  order_.clear();
  order_.shrink_to_fit();
  source_ = nullptr;
}

std::int32_t KdTree::Build(std::uint32_t begin, std::uint32_t end, int depth) {
  const auto id = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back(Node{begin, end, -1, -1, 0, 0.0f, false});
  if (end - begin <= kLeafSize || depth > 60) return id;
  const std::vector<Eigen::Vector3f>& pts = *source_;
  Eigen::Vector3f lo = pts[order_[begin]], hi = lo;
  for (std::uint32_t i = begin; i < end; ++i) {
    lo = lo.cwiseMin(pts[order_[i]]);
    hi = hi.cwiseMax(pts[order_[i]]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  if (hi[axis] <= lo[axis]) {  // all points equal: one weighted point, whatever their number
    nodes_[static_cast<std::size_t>(id)].uniform = true;
    return id;
  }
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) {
                     if (pts[a][axis] != pts[b][axis]) return pts[a][axis] < pts[b][axis];
                     return a < b;
                   });
  const float split = pts[order_[mid]][axis];
  const std::int32_t left = Build(begin, mid, depth + 1);
  const std::int32_t right = Build(mid, end, depth + 1);
  Node& node = nodes_[static_cast<std::size_t>(id)];
  node.left = left;
  node.right = right;
  node.axis = axis;
  node.split = split;
  return id;
}

void KdTree::Nearest(const Eigen::Vector3f& query, std::uint64_t k,
                     std::vector<Neighbour>& heap) const {
  heap.clear();
  if (nodes_.empty() || k == 0) return;
  std::uint64_t total = 0;
  Search(0, query, k, heap, total);
  std::sort_heap(heap.begin(), heap.end());
}

void KdTree::Search(std::int32_t node_id, const Eigen::Vector3f& q, std::uint64_t k,
                    std::vector<Neighbour>& heap, std::uint64_t& total) const {
  const Node& node = nodes_[static_cast<std::size_t>(node_id)];
  if (node.left < 0) {
    for (std::uint32_t i = node.begin; i < node.end; ++i) {
      const float d2 = (points_[i] - q).squaredNorm();
      if (total >= k && d2 >= heap.front().first) continue;
      heap.emplace_back(d2, weight_[i]);
      std::push_heap(heap.begin(), heap.end());
      total += weight_[i];
      // Drop the farthest while the rest still reaches k.
      while (total - heap.front().second >= k) {
        total -= heap.front().second;
        std::pop_heap(heap.begin(), heap.end());
        heap.pop_back();
      }
    }
    return;
  }
  const float diff = q[node.axis] - node.split;
  const std::int32_t near = diff < 0 ? node.left : node.right;
  const std::int32_t far = diff < 0 ? node.right : node.left;
  Search(near, q, k, heap, total);
  if (total < k || diff * diff < heap.front().first) Search(far, q, k, heap, total);
}

}  // namespace landmarker::seg
