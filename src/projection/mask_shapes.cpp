#include "landmarker/projection/mask_shapes.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace landmarker {
namespace {

constexpr float kOnEdge = 1e-4f;  // centres this close to an edge count as inside

float Cross(const Eigen::Vector2f& o, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Calls span(y, x0, x1) for each row of the pixels whose centres lie in the convex polygon (any
// orientation), clipped to width x height.
template <class Span>
void ConvexSpans(const std::vector<Eigen::Vector2f>& polygon, int width, int height, Span&& span) {
  if (polygon.empty()) return;
  float vmin = polygon[0].y(), vmax = polygon[0].y();
  for (const auto& p : polygon) {
    vmin = std::min(vmin, p.y());
    vmax = std::max(vmax, p.y());
  }
  const int y0 = std::max(0, static_cast<int>(std::ceil(vmin - kOnEdge)));
  const int y1 = std::min(height - 1, static_cast<int>(std::floor(vmax + kOnEdge)));
  const std::size_t n = polygon.size();
  for (int y = y0; y <= y1; ++y) {
    const float fy = static_cast<float>(y);
    float xl = std::numeric_limits<float>::infinity(), xr = -xl;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2f& a = polygon[i];
      const Eigen::Vector2f& b = polygon[(i + 1) % n];
      const float lo = std::min(a.y(), b.y()), hi = std::max(a.y(), b.y());
      if (fy < lo - kOnEdge || fy > hi + kOnEdge) continue;
      if (hi - lo < kOnEdge) {  // horizontal edge (or a single point)
        xl = std::min({xl, a.x(), b.x()});
        xr = std::max({xr, a.x(), b.x()});
        continue;
      }
      const float t = std::clamp((fy - a.y()) / (b.y() - a.y()), 0.0f, 1.0f);
      const float x = a.x() + t * (b.x() - a.x());
      xl = std::min(xl, x);
      xr = std::max(xr, x);
    }
    if (xl > xr) continue;
    const int x0 = std::max(0, static_cast<int>(std::ceil(xl - kOnEdge)));
    const int x1 = std::min(width - 1, static_cast<int>(std::floor(xr + kOnEdge)));
    if (x0 <= x1) span(y, x0, x1);
  }
}

// Sets the pixels whose centres lie in the convex polygon (any orientation).
void FillConvex(BinaryMask& mask, const std::vector<Eigen::Vector2f>& polygon) {
  ConvexSpans(polygon, mask.width, mask.height, [&](int y, int x0, int x1) {
    std::uint8_t* row = mask.pixels.data() + static_cast<std::size_t>(y) * mask.width;
    for (int x = x0; x <= x1; ++x) row[x] = 1;
  });
}

cv::Mat AsMat(BinaryMask& mask) { return cv::Mat(mask.height, mask.width, CV_8U, mask.pixels.data()); }

}  // namespace

std::vector<Eigen::Vector2f> ConvexHull(std::vector<Eigen::Vector2f> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2f> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {  // lower chain
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    const auto& p = points[i];
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  return hull;
}

std::vector<Eigen::Vector2f> ConvexHullOfSquares(const std::vector<Eigen::Vector2f>& points,
                                                 const std::vector<float>& half_sides) {
  // Hull of the centres first (cheap), then of the corners of its vertices' squares.
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return points[a].x() < points[b].x() || (points[a].x() == points[b].x() && points[a].y() < points[b].y());
  });
  std::vector<std::size_t> hull(2 * order.size() + 1);
  std::size_t k = 0;
  for (std::size_t i : order) {
    while (k >= 2 && Cross(points[hull[k - 2]], points[hull[k - 1]], points[i]) <= 0) --k;
    hull[k++] = i;
  }
  for (std::size_t j = order.size() - 1, lower = k + 1; j-- > 0;) {
    const std::size_t i = order[j];
    while (k >= lower && Cross(points[hull[k - 2]], points[hull[k - 1]], points[i]) <= 0) --k;
    hull[k++] = i;
  }
  std::vector<Eigen::Vector2f> corners;
  corners.reserve(4 * k);
  for (std::size_t n = 0; n < k; ++n) {
    const Eigen::Vector2f& p = points[hull[n]];
    const float h = half_sides[hull[n]];
    corners.emplace_back(p.x() - h, p.y() - h);
    corners.emplace_back(p.x() + h, p.y() - h);
    corners.emplace_back(p.x() + h, p.y() + h);
    corners.emplace_back(p.x() - h, p.y() + h);
  }
  return ConvexHull(std::move(corners));
}

std::vector<PixelSpan> ConvexPolygonSpans(const std::vector<Eigen::Vector2f>& polygon, int width,
                                          int height) {
  std::vector<PixelSpan> spans;
  ConvexSpans(polygon, width, height, [&](int y, int x0, int x1) { spans.push_back({y, x0, x1}); });
  return spans;
}

BinaryMask RasterizeConvexPolygon(const std::vector<Eigen::Vector2f>& polygon, int width, int height) {
  BinaryMask mask(width, height);
  FillConvex(mask, polygon);
  return mask;
}

namespace {

// Per column bin (a quarter pixel wide) of a group of points, the indices of the squares
// reaching furthest up, down, left and right: the hull of the group is the hull of these.
constexpr float kBin = 0.25f;

struct Bin {
  int top = -1, bottom = -1, left = -1, right = -1;
  float min_u = 0.0f, max_u = 0.0f;  // centres, for gap tests
};

// Calls `emit(indices)` for each run of `members` (point indices) along u, runs being split
// where neighbouring points are more than `gap` apart, with each run reduced to its bins'
// extreme points. `bins` is scratch space.
template <class Emit>
void ReducedRuns(const std::vector<Eigen::Vector2f>& points, const std::vector<float>& half,
                 const std::vector<std::size_t>& members, float gap, std::vector<Bin>& bins,
                 Emit&& emit) {
  if (members.empty()) return;
  float umin = points[members[0]].x(), umax = umin;
  for (std::size_t i : members) {
    umin = std::min(umin, points[i].x());
    umax = std::max(umax, points[i].x());
  }
  const std::size_t count = static_cast<std::size_t>((umax - umin) / kBin) + 1;
  bins.assign(count, Bin{});
  for (std::size_t i : members) {
    const Eigen::Vector2f& p = points[i];
    Bin& b = bins[std::min(count - 1, static_cast<std::size_t>((p.x() - umin) / kBin))];
    const int id = static_cast<int>(i);
    if (b.top < 0) {
      b.top = b.bottom = b.left = b.right = id;
      b.min_u = b.max_u = p.x();
      continue;
    }
    if (p.y() - half[i] < points[b.top].y() - half[b.top]) b.top = id;
    if (p.y() + half[i] > points[b.bottom].y() + half[b.bottom]) b.bottom = id;
    if (p.x() - half[i] < points[b.left].x() - half[b.left]) b.left = id;
    if (p.x() + half[i] > points[b.right].x() + half[b.right]) b.right = id;
    b.min_u = std::min(b.min_u, p.x());
    b.max_u = std::max(b.max_u, p.x());
  }
  std::vector<std::size_t> run;
  float last_u = 0.0f;
  for (const Bin& b : bins) {
    if (b.top < 0) continue;
    if (!run.empty() && b.min_u - last_u > gap) {
      emit(run);
      run.clear();
    }
    for (int id : {b.top, b.bottom, b.left, b.right}) {
      if (std::find(run.end() - std::min<std::ptrdiff_t>(4, static_cast<std::ptrdiff_t>(run.size())),
                    run.end(), static_cast<std::size_t>(id)) == run.end()) {
        run.push_back(static_cast<std::size_t>(id));
      }
    }
    last_u = b.max_u;
  }
  if (!run.empty()) emit(run);
}

void FillHullOf(BinaryMask& mask, const std::vector<Eigen::Vector2f>& points,
                const std::vector<float>& half, const std::vector<std::size_t>& run) {
  std::vector<Eigen::Vector2f> p;
  std::vector<float> h;
  p.reserve(run.size());
  h.reserve(run.size());
  for (std::size_t i : run) {
    p.push_back(points[i]);
    h.push_back(half[i]);
  }
  FillConvex(mask, ConvexHullOfSquares(p, h));
}

}  // namespace

BinaryMask ConvexHullMask(const std::vector<Eigen::Vector2f>& points,
                          const std::vector<float>& half_sides, int width, int height) {
  BinaryMask mask(width, height);
  std::vector<std::size_t> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<Bin> bins;
  ReducedRuns(points, half_sides, all, std::numeric_limits<float>::infinity(), bins,
              [&](const std::vector<std::size_t>& run) { FillHullOf(mask, points, half_sides, run); });
  return mask;
}

BinaryMask SlabHull(const std::vector<Eigen::Vector2f>& points, const std::vector<float>& half_sides,
                    float gap, int width, int height) {
  BinaryMask mask(width, height);
  if (points.empty()) return mask;
  gap = std::max(gap, 1.0f);
  float vmin = points[0].y(), vmax = points[0].y();
  for (const auto& p : points) {
    vmin = std::min(vmin, p.y());
    vmax = std::max(vmax, p.y());
  }
  // Slab s covers [vmin + s * gap / 2, vmin + s * gap / 2 + gap]: every point is in two slabs.
  const float step = 0.5f * gap;
  const int slabs = static_cast<int>(std::floor((vmax - vmin) / step)) + 1;
  std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(slabs));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int s = static_cast<int>(std::floor((points[i].y() - vmin) / step));
    for (int k = std::max(0, s - 1); k <= std::min(slabs - 1, s); ++k) {
      members[static_cast<std::size_t>(k)].push_back(i);
    }
  }
  std::vector<Bin> bins;
  for (const auto& slab : members) {
    ReducedRuns(points, half_sides, slab, gap, bins, [&](const std::vector<std::size_t>& run) {
      FillHullOf(mask, points, half_sides, run);
    });
  }
  return mask;
}

std::vector<float> VerticalRowGaps(const std::vector<Eigen::Vector2f>& points,
                                   const std::vector<float>& quantiles) {
  std::vector<float> result(quantiles.size(), 0.0f);
  if (points.size() < 2) return result;
  // (column, v) of the points in order: columns by a counting sort (they span about the mask's
  // width), each column's v sorted; a plain sort if the columns spread much wider than that.
  int cmin = std::numeric_limits<int>::max(), cmax = std::numeric_limits<int>::min();
  std::vector<std::pair<int, float>> by_column;
  by_column.reserve(points.size());
  for (const auto& p : points) {
    by_column.emplace_back(static_cast<int>(std::floor(p.x() + 0.5f)), p.y());
    cmin = std::min(cmin, by_column.back().first);
    cmax = std::max(cmax, by_column.back().first);
  }
  const std::int64_t span = static_cast<std::int64_t>(cmax) - cmin + 1;
  if (span > 4 * static_cast<std::int64_t>(points.size()) + 4096) {
    std::sort(by_column.begin(), by_column.end());
  } else {
    std::vector<std::size_t> start(static_cast<std::size_t>(span) + 1, 0);
    for (const auto& [c, v] : by_column) ++start[static_cast<std::size_t>(c - cmin) + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<std::pair<int, float>> sorted(by_column.size());
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (const auto& cv : by_column) sorted[next[static_cast<std::size_t>(cv.first - cmin)]++] = cv;
    for (std::size_t c = 0; c + 1 < start.size(); ++c) {
      std::sort(sorted.begin() + static_cast<std::ptrdiff_t>(start[c]),
                sorted.begin() + static_cast<std::ptrdiff_t>(start[c + 1]));
    }
    by_column.swap(sorted);
  }
  std::vector<float> gaps;
  for (std::size_t i = 1; i < by_column.size(); ++i) {
    if (by_column[i].first != by_column[i - 1].first) continue;
    const float d = by_column[i].second - by_column[i - 1].second;
    if (d >= 1.0f) gaps.push_back(d);
  }
  if (gaps.empty()) return result;
  std::sort(gaps.begin(), gaps.end());
  for (std::size_t n = 0; n < quantiles.size(); ++n) {
    const float q = std::clamp(quantiles[n], 0.0f, 1.0f);
    result[n] = gaps[static_cast<std::size_t>(q * static_cast<float>(gaps.size() - 1))];
  }
  return result;
}

BinaryMask CloseColumns(const BinaryMask& mask, int max_gap, int edge_gap) {
  BinaryMask out = mask;
  if (max_gap <= 0) return out;
  // Each row's first and last set pixel: a pixel strictly between them has the mask on both
  // sides. Only needed when some gaps are left open at the edge.
  std::vector<int> row_first(static_cast<std::size_t>(mask.height), mask.width);
  std::vector<int> row_last(row_first.size(), -1);
  if (edge_gap < max_gap) {
    for (int y = 0; y < mask.height; ++y) {
      for (int x = 0; x < mask.width; ++x) {
        if (!mask.at(x, y)) continue;
        row_first[static_cast<std::size_t>(y)] = std::min(row_first[static_cast<std::size_t>(y)], x);
        row_last[static_cast<std::size_t>(y)] = x;
      }
    }
  }
  const auto inside = [&](int x, int y0, int y1) {
    for (int y = y0; y <= y1; ++y) {
      const auto r = static_cast<std::size_t>(y);
      if (x <= row_first[r] || x >= row_last[r]) return false;
    }
    return true;
  };
  for (int x = 0; x < mask.width; ++x) {
    int last = -1;  // last set row in this column
    for (int y = 0; y < mask.height; ++y) {
      if (!mask.at(x, y)) continue;
      const int gap = y - last - 1;
      if (last >= 0 && gap <= max_gap && (gap <= edge_gap || inside(x, last + 1, y - 1))) {
        for (int f = last + 1; f < y; ++f) out.set(x, f);
      }
      last = y;
    }
  }
  return out;
}

BinaryMask ExtendColumnTops(const BinaryMask& mask, int rows) {
  BinaryMask out = mask;
  if (rows <= 0) return out;
  for (int x = 0; x < mask.width; ++x) {
    int top = 0;
    while (top < mask.height && !mask.at(x, top)) ++top;
    for (int y = std::max(0, top - rows); y < top && top < mask.height; ++y) out.set(x, y);
  }
  return out;
}

BinaryMask CloseMask(const BinaryMask& mask, int kernel) {
  if (kernel <= 1 || mask.pixels.empty()) return mask;
  kernel |= 1;
  // Closing by a disc through exact Euclidean distance transforms (cost independent of the
  // disc size): dilate = within r of the set, then erode = further than r from the rest.
  // The disc: offsets with dx^2 + dy^2 <= r^2 (distances are square roots of integers).
  const double r = 0.5 * (kernel - 1) + 1e-3;
  BinaryMask copy = mask;
  cv::Mat padded;
  cv::copyMakeBorder(AsMat(copy), padded, kernel, kernel, kernel, kernel, cv::BORDER_REPLICATE);
  cv::Mat outside = padded == 0, distance;
  cv::distanceTransform(outside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat dilated_complement = distance > r;  // not reached by the dilation
  cv::distanceTransform(~dilated_complement, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const cv::Mat closed = distance > r;
  BinaryMask out(mask.width, mask.height);
  cv::Mat view = AsMat(out);
  closed(cv::Rect(kernel, kernel, mask.width, mask.height)).copyTo(view);
  for (auto& p : out.pixels) p = p ? 1 : 0;
  return out;
}

BinaryMask FillHoles(const BinaryMask& mask) {
  const int w = mask.width, h = mask.height;
  if (w <= 0 || h <= 0) return mask;
  BinaryMask outside(w, h);
  std::vector<int> stack;
  auto seed = [&](int x, int y) {
    if (!mask.at(x, y) && !outside.at(x, y)) {
      outside.set(x, y);
      stack.push_back(y * w + x);
    }
  };
  for (int x = 0; x < w; ++x) {
    seed(x, 0);
    seed(x, h - 1);
  }
  for (int y = 0; y < h; ++y) {
    seed(0, y);
    seed(w - 1, y);
  }
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const int x = i % w, y = i / w;
    if (x > 0) seed(x - 1, y);
    if (x + 1 < w) seed(x + 1, y);
    if (y > 0) seed(x, y - 1);
    if (y + 1 < h) seed(x, y + 1);
  }
  BinaryMask out(w, h);
  for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = outside.pixels[i] ? 0 : 1;
  return out;
}

}  // namespace landmarker
