#include "landmarker/sim/bvh.h"

#include "landmarker/core/error.h"

#include <algorithm>
#include <cmath>

namespace landmarker::sim {
namespace {

constexpr int kLeafSize = 4;
constexpr int kBins = 16;
constexpr int kMaxDepth = 44;  // the traversal stack holds 2 entries per level

double HalfArea(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d e = (hi - lo).cwiseMax(0.0);
  return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
}

// Rounds outwards so that the float box contains the double box.
float Down(double x) {
  const float f = static_cast<float>(x);
  return std::nextafter(f - 1e-5f * (1.0f + std::abs(f)), -std::numeric_limits<float>::infinity());
}
float Up(double x) {
  const float f = static_cast<float>(x);
  return std::nextafter(f + 1e-5f * (1.0f + std::abs(f)), std::numeric_limits<float>::infinity());
}

}  // namespace

Bvh::Bvh(const std::vector<Shape>& shapes) : shapes_(shapes.data()) {
  const std::size_t n = shapes.size();
  if (n == 0) return;
  std::vector<Eigen::Vector3d> lo(n), hi(n), centre(n);
  for (std::size_t i = 0; i < n; ++i) {
    ShapeBounds(shapes[i], lo[i], hi[i]);
    centre[i] = 0.5 * (lo[i] + hi[i]);
  }
  std::vector<int> items(n);
  for (std::size_t i = 0; i < n; ++i) items[i] = static_cast<int>(i);
  nodes_.reserve(2 * n);
  order_.reserve(n);
  BuildRecursive(items, 0, static_cast<int>(n), lo, hi, centre, 0);
}

int Bvh::BuildRecursive(std::vector<int>& items, int begin, int end,
                        const std::vector<Eigen::Vector3d>& lo,
                        const std::vector<Eigen::Vector3d>& hi,
                        const std::vector<Eigen::Vector3d>& centre, int depth) {
  depth_ = std::max(depth_, depth);
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d box_lo = Eigen::Vector3d::Constant(kNoHit);
  Eigen::Vector3d box_hi = Eigen::Vector3d::Constant(-kNoHit);
  Eigen::Vector3d c_lo = box_lo, c_hi = box_hi;
  for (int i = begin; i < end; ++i) {
    const auto k = static_cast<std::size_t>(items[static_cast<std::size_t>(i)]);
    box_lo = box_lo.cwiseMin(lo[k]);
    box_hi = box_hi.cwiseMax(hi[k]);
    c_lo = c_lo.cwiseMin(centre[k]);
    c_hi = c_hi.cwiseMax(centre[k]);
  }
  {
    Node& node = nodes_[static_cast<std::size_t>(index)];
    for (int a = 0; a < 3; ++a) {
      node.lo[a] = Down(box_lo[a]);
      node.hi[a] = Up(box_hi[a]);
    }
  }
  const int count = end - begin;
  auto make_leaf = [&] {
    Node& node = nodes_[static_cast<std::size_t>(index)];
    node.first = static_cast<std::int32_t>(order_.size());
    node.count = static_cast<std::uint16_t>(count);
    for (int i = begin; i < end; ++i) order_.push_back(items[static_cast<std::size_t>(i)]);
    return index;
  };
  if (count <= kLeafSize) return make_leaf();

  // Binned SAH over the centroid bounds.
  int best_axis = -1;
  int best_split = 0;
  double best_cost = kNoHit;
  for (int axis = 0; axis < 3; ++axis) {
    const double extent = c_hi[axis] - c_lo[axis];
    if (extent <= 1e-12) continue;
    Eigen::Vector3d bin_lo[kBins], bin_hi[kBins];
    int bin_count[kBins] = {};
    for (int b = 0; b < kBins; ++b) {
      bin_lo[b] = Eigen::Vector3d::Constant(kNoHit);
      bin_hi[b] = Eigen::Vector3d::Constant(-kNoHit);
    }
    for (int i = begin; i < end; ++i) {
      const auto k = static_cast<std::size_t>(items[static_cast<std::size_t>(i)]);
      int b = static_cast<int>((centre[k][axis] - c_lo[axis]) / extent * kBins);
      b = std::clamp(b, 0, kBins - 1);
      ++bin_count[b];
      bin_lo[b] = bin_lo[b].cwiseMin(lo[k]);
      bin_hi[b] = bin_hi[b].cwiseMax(hi[k]);
    }
    double right_area[kBins];
    int right_count[kBins];
    Eigen::Vector3d acc_lo = Eigen::Vector3d::Constant(kNoHit), acc_hi = -acc_lo;
    int acc = 0;
    for (int b = kBins - 1; b > 0; --b) {
      acc_lo = acc_lo.cwiseMin(bin_lo[b]);
      acc_hi = acc_hi.cwiseMax(bin_hi[b]);
      acc += bin_count[b];
      right_area[b] = HalfArea(acc_lo, acc_hi);
      right_count[b] = acc;
    }
    acc_lo = Eigen::Vector3d::Constant(kNoHit);
    acc_hi = -acc_lo;
    acc = 0;
    for (int b = 0; b < kBins - 1; ++b) {
      acc_lo = acc_lo.cwiseMin(bin_lo[b]);
      acc_hi = acc_hi.cwiseMax(bin_hi[b]);
      acc += bin_count[b];
      if (acc == 0 || right_count[b + 1] == 0) continue;
      const double cost = HalfArea(acc_lo, acc_hi) * acc + right_area[b + 1] * right_count[b + 1];
      if (cost < best_cost) {
        best_cost = cost;
        best_axis = axis;
        best_split = b;
      }
    }
  }
  const double leaf_cost = HalfArea(box_lo, box_hi) * count;
  const bool cannot_split = best_axis < 0 || depth >= kMaxDepth;
  if (cannot_split && count > 65535) {
    throw Error(ErrorKind::kRuntime, "BVH leaf too large (degenerate scene)");
  }
  if (cannot_split || (count <= 16 && best_cost >= leaf_cost)) return make_leaf();
  const double extent = c_hi[best_axis] - c_lo[best_axis];
  auto* mid_ptr = std::partition(
      items.data() + begin, items.data() + end, [&](int k) {
        int b = static_cast<int>((centre[static_cast<std::size_t>(k)][best_axis] - c_lo[best_axis]) /
                                 extent * kBins);
        return std::clamp(b, 0, kBins - 1) <= best_split;
      });
  int mid = static_cast<int>(mid_ptr - items.data());
  if (mid == begin || mid == end) mid = begin + count / 2;
  BuildRecursive(items, begin, mid, lo, hi, centre, depth + 1);
  const int right = BuildRecursive(items, mid, end, lo, hi, centre, depth + 1);
  Node& node = nodes_[static_cast<std::size_t>(index)];
  node.first = right;
  node.count = 0;
  node.axis = static_cast<std::uint8_t>(best_axis);
  return index;
}

RayHit Bvh::Cast(const Ray& ray, double t_min, double t_max) const {
  return Traverse(ray, t_min, t_max, [](int) { return true; });
}

}  // namespace landmarker::sim
