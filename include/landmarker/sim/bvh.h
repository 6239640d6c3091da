#pragma once
// A bounding-volume hierarchy over the world's shapes for closest-hit ray casting: binned-SAH
// build, float node bounds padded outwards (so the float test never rejects a shape the exact
// double test would hit), ordered stack traversal. Immutable after Build, safe to query from
// many threads at once.

#include "landmarker/sim/geometry.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace landmarker::sim {

/// The first surface a ray meets: distance and the index of the shape (-1: nothing).
struct RayHit {
  double t = kNoHit;
  int shape = -1;
  bool hit() const { return shape >= 0; }
};

class Bvh {
 public:
  Bvh() = default;
  /// Builds over `shapes`; the BVH keeps a pointer to their buffer, so they must not change or
  /// reallocate afterwards (moving the vector is fine).
  explicit Bvh(const std::vector<Shape>& shapes);

  /// Closest hit with t in (t_min, t_max).
  RayHit Cast(const Ray& ray, double t_min, double t_max) const;
  /// Closest hit among shapes for which accept(shape index) is true.
  template <class Accept>
  RayHit CastFiltered(const Ray& ray, double t_min, double t_max, const Accept& accept) const;

  std::size_t node_count() const { return nodes_.size(); }
  int depth() const { return depth_; }

 private:
  struct Node {
    float lo[3];
    float hi[3];
    std::int32_t first = 0;  ///< leaf: first index into order_; inner: right child
    std::uint16_t count = 0;  ///< > 0 for leaves
    std::uint8_t axis = 0;    ///< split axis of inner nodes (for front-to-back order)
  };
  int BuildRecursive(std::vector<int>& items, int begin, int end,
                     const std::vector<Eigen::Vector3d>& lo, const std::vector<Eigen::Vector3d>& hi,
                     const std::vector<Eigen::Vector3d>& centre, int depth);
  template <class Accept>
  RayHit Traverse(const Ray& ray, double t_min, double t_max, const Accept& accept) const;

  const Shape* shapes_ = nullptr;  ///< the vector's buffer (survives moving the vector)
  std::vector<Node> nodes_;
  std::vector<int> order_;
  int depth_ = 0;
};

// ---- implementation of the templates --------------------------------------------------------

template <class Accept>
RayHit Bvh::Traverse(const Ray& ray, double t_min, double t_max, const Accept& accept) const {
  RayHit best;
  best.t = t_max;
  if (nodes_.empty()) return RayHit{};
  const float ox = static_cast<float>(ray.origin.x());
  const float oy = static_cast<float>(ray.origin.y());
  const float oz = static_cast<float>(ray.origin.z());
  const float ix = static_cast<float>(1.0 / ray.direction.x());
  const float iy = static_cast<float>(1.0 / ray.direction.y());
  const float iz = static_cast<float>(1.0 / ray.direction.z());
  auto box_entry = [&](const Node& n, float t_limit) {
    // Slab test; NaN-safe ordering (0 * inf) falls out as "no hit" only for degenerate boxes.
    float t0x = (n.lo[0] - ox) * ix, t1x = (n.hi[0] - ox) * ix;
    float t0y = (n.lo[1] - oy) * iy, t1y = (n.hi[1] - oy) * iy;
    float t0z = (n.lo[2] - oz) * iz, t1z = (n.hi[2] - oz) * iz;
    if (t0x > t1x) std::swap(t0x, t1x);
    if (t0y > t1y) std::swap(t0y, t1y);
    if (t0z > t1z) std::swap(t0z, t1z);
    const float t_enter = std::max(std::max(t0x, t0y), std::max(t0z, 0.0f));
    const float t_exit = std::min(std::min(t1x, t1y), std::min(t1z, t_limit));
    return t_enter <= t_exit ? t_enter : std::numeric_limits<float>::infinity();
  };
  // Children are box-tested before they are pushed; the nearer one is visited first and a
  // popped node is skipped when the best hit so far is already closer than its box.
  struct Entry {
    int node;
    float t;
  };
  Entry stack[96];
  int top = 0;
  const float inf = std::numeric_limits<float>::infinity();
  // Box tests stop at the best hit so far (padded: the float boxes are approximate).
  float best_limit = static_cast<float>(t_max) * 1.0001f + 1e-4f;
  auto limit = [&] { return best_limit; };
  {
    const float t_root = box_entry(nodes_[0], limit());
    if (t_root == inf) return RayHit{};
    stack[top++] = {0, t_root};
  }
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.t > limit()) continue;
    const Node& node = nodes_[static_cast<std::size_t>(entry.node)];
    if (node.count > 0) {
      for (int k = 0; k < node.count; ++k) {
        const int index = order_[static_cast<std::size_t>(node.first + k)];
        if (!accept(index)) continue;
        const double t = IntersectShape(shapes_[index], ray, t_min, best.t);
        if (t < best.t) {
          best.t = t;
          best.shape = index;
          best_limit = static_cast<float>(t) * 1.0001f + 1e-4f;
        }
      }
      continue;
    }
    // Inner node: the left child follows it, the right child is `first`.
    const int left = entry.node + 1;
    const int right = node.first;
    const float t_left = box_entry(nodes_[static_cast<std::size_t>(left)], limit());
    const float t_right = box_entry(nodes_[static_cast<std::size_t>(right)], limit());
    if (t_left <= t_right) {
      if (t_right != inf) stack[top++] = {right, t_right};
      if (t_left != inf) stack[top++] = {left, t_left};
    } else {
      if (t_left != inf) stack[top++] = {left, t_left};
      stack[top++] = {right, t_right};
    }
  }
  if (best.shape < 0) best.t = kNoHit;
  return best;
}

template <class Accept>
RayHit Bvh::CastFiltered(const Ray& ray, double t_min, double t_max, const Accept& accept) const {
  return Traverse(ray, t_min, t_max, accept);
}

}  // namespace landmarker::sim
