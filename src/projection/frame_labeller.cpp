#include "landmarker/projection/frame_labeller.h"

#include "landmarker/projection/camera_view.h"
#include "landmarker/projection/mask_shapes.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

namespace landmarker {
namespace {

using Clock = std::chrono::steady_clock;

double MillisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

float Median(std::vector<float> values) {
  if (values.empty()) return 0.0f;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

int OddKernel(double size, const ProjectionOptions& o) {
  int k = static_cast<int>(std::lround(size));
  k = std::clamp(k, o.min_kernel_px, o.max_kernel_px);
  return k | 1;
}

// Quantile of the vertical gaps between a landmark's rows of points that column closing bridges
// (0.9: the scan-line gaps, not the rare larger holes; 0.5 bridged too little, 1.0 gained
// only 0.002 mask IoU more on the simulated drive).
constexpr float kRowGapQuantile = 0.9f;
// At the outline's edge (a gap with no mask beside it on one side in some row) only gaps of up to
// this many median gaps (the scan-line spacing) are closed: in a far tree's low branches the
// quantile is the gap from one branch to the next, and closing over it widened the trunk under
// every branch (simulated drive 1's tree GT 22 at 71 m: gaps of 11 rows, lines 3.5). Inside the
// outline (holes in a crown) the quantile still holds.
constexpr float kEdgeGapLines = 2.0f;

int PixelOf(float u) { return static_cast<int>(std::floor(u + 0.5f)); }

// A rectangle of the image [x0, x0 + w) x [y0, y0 + h).
struct Roi {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  bool empty() const { return w <= 0 || h <= 0; }
  bool Contains(int x, int y) const { return x >= x0 && y >= y0 && x < x0 + w && y < y0 + h; }
  std::size_t Index(int x, int y) const { return static_cast<std::size_t>(y - y0) * w + (x - x0); }
};

// A mask pixel the depth buffer cut (something nearer is there), until the overlaps decide.
constexpr std::uint8_t kCutPixel = 2;
// What a landmark shows at a pixel of its ROI: one of its points' centres, its stem's silhouette.
constexpr std::uint8_t kCentreShown = 1;
constexpr std::uint8_t kStemShown = 2;
// Added to a claim's depth where the landmark's surface is not what the map shows [m].
constexpr float kNotSeenHere = 1e4f;

// One landmark in this frame, from its projected points to its candidate mask.
struct LandmarkFrame {
  int k = -1;                          // landmark index; -1 = not in view
  std::vector<ProjectedPoint> points;  // in front and within the (margin) field of view
  std::vector<std::uint32_t> cloud_index;  // per projected point, its index in the cloud
  std::vector<SplatSize> splats;
  std::vector<float> footprint;
  std::vector<std::uint8_t> visible;   // per point; 0 for points outside the image
  int image_points = 0;
  int visible_points = 0;
  bool kept = false;                   // passed the visibility rules
  Roi roi;
  std::vector<float> own;              // own nearest depth per ROI pixel (kNoDepth: none)
  std::vector<std::uint8_t> shown;     // per ROI pixel: kCentreShown | kStemShown, or 0
  std::vector<float> depth;            // own depth spread over the kernel, for cuts and overlaps
  BinaryMask mask;                     // roi.w x roi.h
  std::vector<std::uint32_t> cut;      // ROI indices of the mask's kCutPixel pixels
};

// The landmark's own depth over the ROI: the nearest of its splats per pixel; and the pixels
// its points' centres fall in.
void RenderOwnDepth(LandmarkFrame& lf) {
  const Roi& roi = lf.roi;
  lf.own.assign(static_cast<std::size_t>(roi.w) * roi.h, kNoDepth);
  lf.shown.assign(lf.own.size(), 0);
  for (std::size_t i = 0; i < lf.points.size(); ++i) {
    const ProjectedPoint& p = lf.points[i];
    const int px = PixelOf(p.u), py = PixelOf(p.v);
    if (roi.Contains(px, py)) lf.shown[roi.Index(px, py)] = kCentreShown;
    int x0, x1, y0, y1;
    SplatSpan(p.u, lf.splats[i].half_u, x0, x1);
    SplatSpan(p.v, lf.splats[i].half_v, y0, y1);
    x0 = std::max(x0, roi.x0);
    y0 = std::max(y0, roi.y0);
    x1 = std::min(x1, roi.x0 + roi.w - 1);
    y1 = std::min(y1, roi.y0 + roi.h - 1);
    for (int y = y0; y <= y1; ++y) {
      float* row = lf.own.data() + roi.Index(x0, y);
      for (int x = 0; x <= x1 - x0; ++x) row[x] = std::min(row[x], p.depth);
    }
  }
}

// Own depth spread by a square min filter of `kernel` px (separable: its cost does not grow
// with the kernel), and `fallback` where there is still nothing.
std::vector<float> SpreadDepth(const std::vector<float>& own, const Roi& roi, int kernel, float fallback) {
  cv::Mat src(roi.h, roi.w, CV_32F, const_cast<float*>(own.data()));
  cv::Mat spread;
  if (kernel > 1) {
    cv::erode(src, spread, cv::Mat::ones(kernel, kernel, CV_8U), cv::Point(-1, -1), 1,
              cv::BORDER_CONSTANT, cv::Scalar(kNoDepth));
  } else {
    spread = src.clone();
  }
  std::vector<float> out(own.size());
  for (int y = 0; y < roi.h; ++y) {
    const float* row = spread.ptr<float>(y);
    for (int x = 0; x < roi.w; ++x) {
      out[static_cast<std::size_t>(y) * roi.w + x] = std::isfinite(row[x]) ? row[x] : fallback;
    }
  }
  return out;
}

// Sets the pixels of the square of half side `half` around `centre`, clipped to the mask.
void FillSquare(BinaryMask& mask, const Eigen::Vector2f& centre, float half) {
  int x0, x1, y0, y1;
  SplatSpan(centre.x(), half, x0, x1);
  SplatSpan(centre.y(), half, y0, y1);
  for (int y = std::max(y0, 0); y <= std::min(y1, mask.height - 1); ++y) {
    for (int x = std::max(x0, 0); x <= std::min(x1, mask.width - 1); ++x) mask.set(x, y);
  }
}

// Draws the thin parts of a landmark into its mask: each thin point's square and a segment as
// wide as the narrower square to each neighbour along its line (both projected).
template <class HalfSide>
void DrawThinParts(LandmarkFrame& lf, const ThinParts& parts, const Eigen::Vector2f& origin,
                   HalfSide&& square_half) {
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> projected(parts.thin.size(), kNone);  // cloud index -> point
  for (std::size_t i = 0; i < lf.points.size(); ++i) {
    projected[lf.cloud_index[i]] = static_cast<std::uint32_t>(i);
  }
  cv::Mat view(lf.roi.h, lf.roi.w, CV_8U, lf.mask.pixels.data());
  const auto at = [&](std::uint32_t i) {
    const Eigen::Vector2f q = Eigen::Vector2f(lf.points[i].u, lf.points[i].v) - origin;
    // cv::line takes integer pixels in fixed point: 4 fractional bits.
    return cv::Point(static_cast<int>(std::lround(q.x() * 16.0f)),
                     static_cast<int>(std::lround(q.y() * 16.0f)));
  };
  for (std::size_t i = 0; i < lf.points.size(); ++i) {
    if (!parts.thin[lf.cloud_index[i]]) continue;
    FillSquare(lf.mask, Eigen::Vector2f(lf.points[i].u, lf.points[i].v) - origin, square_half(i));
  }
  for (const auto& [a, b] : parts.links) {
    const std::uint32_t i = projected[a], j = projected[b];
    if (i == kNone || j == kNone) continue;
    const float side = 2.0f * std::min(square_half(i), square_half(j));
    const int width = std::max(1, static_cast<int>(std::lround(side)));
    cv::line(view, at(i), at(j), cv::Scalar(1), width, cv::LINE_8, 4);
  }
}

// The silhouette of one stem section in the image: the convex hull of its two end circles
// projected (the projection of a cylinder is the hull of its ends' projections), and the depth
// of its nearest circle point.
struct Silhouette {
  std::vector<Eigen::Vector2f> polygon;
  float depth = kNoDepth;
  float diameter_px = 0.0f;  // the stem's width at its nearest circle point
};

constexpr int kCirclePoints = 16;

// One per section; a section with a circle point outside the view gets an empty polygon.
std::vector<Silhouette> StemSilhouettes(const std::vector<StemSection>& stem, const CameraView& view) {
  std::vector<Silhouette> out;
  std::vector<Eigen::Vector2f> uv;
  ProjectedPoint p;
  for (const StemSection& s : stem) {
    uv.clear();
    float depth = kNoDepth;
    for (int i = 0; i < kCirclePoints; ++i) {
      const float a = static_cast<float>(2.0 * M_PI * i / kCirclePoints);
      const Eigen::Vector3f offset(s.radius * std::cos(a), s.radius * std::sin(a), 0.0f);
      if (!view.Project(s.bottom + offset, p)) break;
      uv.emplace_back(p.u, p.v);
      depth = std::min(depth, p.depth);
      if (!view.Project(s.top + offset, p)) break;
      uv.emplace_back(p.u, p.v);
      depth = std::min(depth, p.depth);
    }
    out.push_back(uv.size() == 2 * kCirclePoints
                      ? Silhouette{ConvexHull(uv), depth, 2.0f * s.radius * view.focal() / depth}
                      : Silhouette{});
  }
  return out;
}

// Projects a landmark, decides which of its points are visible and builds its candidate mask.
void ProcessLandmark(LandmarkFrame& lf, const LandmarkCloud& cloud, const CameraView& view,
                     const DepthBuffer& depth, const ProjectionOptions& o) {
  const int W = depth.width, H = depth.height;
  const float focal = view.focal();
  ProjectedPoint p;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!view.Project(cloud.points[i], p)) continue;
    lf.points.push_back(p);
    lf.cloud_index.push_back(static_cast<std::uint32_t>(i));
    lf.splats.push_back(SplatOf(p, view.RotateToCamera(cloud.normal[i]), cloud.footprint[i], focal, o));
    lf.footprint.push_back(cloud.footprint[i]);
  }
  if (lf.points.empty()) return;

  // Expected distance between neighbouring projected points, which sets the kernels.
  std::vector<float> footprints = lf.footprint, depths;
  depths.reserve(lf.points.size());
  float zmin = kNoDepth;
  for (const auto& q : lf.points) {
    depths.push_back(q.depth);
    zmin = std::min(zmin, q.depth);
  }
  const double spacing_px = focal * Median(footprints) / std::max(Median(depths), 1e-3f);
  const bool hull = o.mask_method == "hull";
  const int kernel = hull ? OddKernel(o.concave_edge_factor * spacing_px, o)
                          : OddKernel(o.closing_factor * spacing_px, o);

  // Hulls take the landmark's body; its thin parts are drawn as segments afterwards.
  const std::vector<std::uint8_t>& thin = cloud.thin.thin;
  const auto thin_points = std::count(thin.begin(), thin.end(), 1);
  const bool split = hull && thin.size() == cloud.points.size() && thin_points > 0 &&
                     thin_points < static_cast<std::ptrdiff_t>(thin.size());
  const bool concave = hull && o.hull_shape != "convex";
  // Concave hulls: gaps between the body's rows of points. Scan lines project a fixed angle
  // apart, often further than the kernel (set by the point spacing along a line): columns are
  // closed over the typical gap (at the outline's edge over two line gaps at most), and the top
  // rises by a share of the median gap (the line spacing itself). Gaps do not depend on the
  // ROI, so they are taken before it.
  float row_gap = 0.0f, edge_gap = 0.0f, line_gap = 0.0f;
  if (concave) {
    std::vector<Eigen::Vector2f> body;
    body.reserve(lf.points.size());
    for (std::size_t i = 0; i < lf.points.size(); ++i) {
      if (!(split && thin[lf.cloud_index[i]])) body.emplace_back(lf.points[i].u, lf.points[i].v);
    }
    const std::vector<float> gaps = VerticalRowGaps(body, {kRowGapQuantile, 0.5f});
    row_gap = std::min(gaps[0], static_cast<float>(o.max_kernel_px));
    line_gap = std::min(gaps[1], static_cast<float>(o.max_kernel_px));
    edge_gap = std::min(row_gap, kEdgeGapLines * line_gap);
  }
  const int top_rise = concave ? static_cast<int>(std::lround(o.top_extension * line_gap)) : 0;

  // ROI: the points' splats and the stem's silhouette, padded by the kernel (at the top also by
  // the top rise), clipped to the image.
  float umin = kNoDepth, umax = -kNoDepth, vmin = kNoDepth, vmax = -kNoDepth;
  for (std::size_t i = 0; i < lf.points.size(); ++i) {
    umin = std::min(umin, lf.points[i].u - lf.splats[i].half_u);
    umax = std::max(umax, lf.points[i].u + lf.splats[i].half_u);
    vmin = std::min(vmin, lf.points[i].v - lf.splats[i].half_v);
    vmax = std::max(vmax, lf.points[i].v + lf.splats[i].half_v);
  }
  std::vector<Silhouette> stem = StemSilhouettes(cloud.stem, view);
  for (const Silhouette& s : stem) {
    for (const auto& q : s.polygon) {
      umin = std::min(umin, q.x());
      umax = std::max(umax, q.x());
      vmin = std::min(vmin, q.y());
      vmax = std::max(vmax, q.y());
    }
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(umin)) - kernel);
  const int y0 = std::max(0, static_cast<int>(std::floor(vmin)) - std::max(kernel, top_rise));
  const int x1 = std::min(W - 1, static_cast<int>(std::ceil(umax)) + kernel);
  const int y1 = std::min(H - 1, static_cast<int>(std::ceil(vmax)) + kernel);
  lf.roi = {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  if (lf.roi.empty()) return;
  RenderOwnDepth(lf);

  // A point is visible when the nearest thing at its pixel is (within tolerance) the landmark
  // itself: the far side of a tree crown counts, a car in front does not.
  lf.visible.assign(lf.points.size(), 0);
  for (std::size_t i = 0; i < lf.points.size(); ++i) {
    const ProjectedPoint& q = lf.points[i];
    if (!view.InImage(q.u, q.v)) continue;
    ++lf.image_points;
    const int x = PixelOf(q.u), y = PixelOf(q.v);
    const float mine = lf.own[lf.roi.Index(x, y)];
    if (depth.at(x, y) >= mine - DepthTolerance(mine, o)) {
      lf.visible[i] = 1;
      ++lf.visible_points;
    }
  }
  if (lf.image_points == 0 || lf.visible_points < o.min_visible_points ||
      lf.visible_points < o.min_visible_fraction * lf.image_points) {
    return;
  }
  lf.kept = true;

  // The shape: hull of all points (their squares), or the visible points' squares closed.
  std::vector<Eigen::Vector2f> uv;
  std::vector<float> half;
  const float extent = static_cast<float>(o.point_extent);
  const Eigen::Vector2f origin(static_cast<float>(lf.roi.x0), static_cast<float>(lf.roi.y0));
  const auto square_half = [&](std::size_t i) {
    return 0.5f * extent * focal * lf.footprint[i] / lf.points[i].depth;
  };
  // Points on a section whose silhouette is drawn wide enough are left to it: their noise is
  // not hulled. Narrower silhouettes are within a pixel of the fit's error, and the hull of the
  // points there is the better outline. The end sections stay hulled as well: the hull reaches
  // a little beyond the last points (squares, top rise), the cylinder's ends do not.
  const bool has_sections = cloud.stem_section.size() == cloud.points.size();
  const auto on_drawn_stem = [&](std::uint32_t c) {
    if (!has_sections) return false;
    const int k = cloud.stem_section[c];
    if (k <= 0 || k + 1 >= static_cast<int>(stem.size())) return false;
    const Silhouette& s = stem[static_cast<std::size_t>(k)];
    return !s.polygon.empty() && s.diameter_px >= o.stem_points_min_px;
  };
  for (std::size_t i = 0; i < lf.points.size(); ++i) {
    if (!hull && !lf.visible[i]) continue;
    if (split && thin[lf.cloud_index[i]]) continue;
    if (hull && on_drawn_stem(lf.cloud_index[i])) continue;
    uv.push_back(Eigen::Vector2f(lf.points[i].u, lf.points[i].v) - origin);
    half.push_back(square_half(i));
  }
  if (hull && o.hull_shape == "convex") {
    lf.mask = ConvexHullMask(uv, half, lf.roi.w, lf.roi.h);
  } else if (hull) {
    const BinaryMask slabs = SlabHull(uv, half, static_cast<float>(kernel), lf.roi.w, lf.roi.h);
    lf.mask = ExtendColumnTops(
        FillHoles(CloseColumns(slabs, static_cast<int>(std::ceil(row_gap)),
                               static_cast<int>(std::ceil(edge_gap)))),
        top_rise);
  } else {
    BinaryMask marks(lf.roi.w, lf.roi.h);
    for (std::size_t n = 0; n < uv.size(); ++n) FillSquare(marks, uv[n], half[n]);
    lf.mask = CloseMask(marks, kernel);
  }
  if (split) DrawThinParts(lf, cloud.thin, origin, square_half);
  // The stem's silhouette, at the depth of the stem's front where the landmark has no depth of
  // its own (the side the LiDAR did not see), so that a landmark in front of it keeps its pixels.
  for (Silhouette& s : stem) {
    if (s.polygon.empty()) continue;
    for (auto& q : s.polygon) q -= origin;
    for (const PixelSpan& span : ConvexPolygonSpans(s.polygon, lf.roi.w, lf.roi.h)) {
      const std::size_t row = static_cast<std::size_t>(span.y) * lf.roi.w;
      for (int x = span.x0; x <= span.x1; ++x) {
        lf.mask.pixels[row + x] = 1;
        lf.shown[row + x] |= kStemShown;
        float& own = lf.own[row + x];
        if (own == kNoDepth) own = s.depth;
      }
    }
  }

  // Cut: remove pixels where something else is clearly nearer than the landmark.
  lf.depth = SpreadDepth(lf.own, lf.roi, kernel, zmin);
  for (int y = 0; y < lf.roi.h; ++y) {
    for (int x = 0; x < lf.roi.w; ++x) {
      const std::size_t r = static_cast<std::size_t>(y) * lf.roi.w + x;
      if (!lf.mask.pixels[r]) continue;
      const float mine = lf.depth[r];
      if (depth.at(lf.roi.x0 + x, lf.roi.y0 + y) < mine - DepthTolerance(mine, o)) {
        lf.mask.pixels[r] = kCutPixel;
        lf.cut.push_back(static_cast<std::uint32_t>(r));
      }
    }
  }
}

// Who gets each pixel of the union of the kept landmarks' ROIs: claimant n >= 0 is frames[n]'s
// mask, -2 - n a back claim of frames[n]'s cut pixel, -1 nobody.
struct Claims {
  Roi all;
  std::vector<float> claim;  // the winning claim's key (depth, plus kNotSeenHere where unseen)
  std::vector<int> claimant;
};

// The union of the kept landmarks' ROIs (empty when none is kept).
Roi UnionOfKeptRois(const std::vector<LandmarkFrame>& frames, int W, int H) {
  Roi all{W, H, 0, 0};
  int x1 = -1, y1 = -1;
  for (const LandmarkFrame& lf : frames) {
    if (!lf.kept) continue;
    all.x0 = std::min(all.x0, lf.roi.x0);
    all.y0 = std::min(all.y0, lf.roi.y0);
    x1 = std::max(x1, lf.roi.x0 + lf.roi.w);
    y1 = std::max(y1, lf.roi.y0 + lf.roi.h);
  }
  all.w = std::max(0, x1 - all.x0);
  all.h = std::max(0, y1 - all.y0);
  return all;
}

Claims ClaimPixels(const std::vector<LandmarkFrame>& frames, const DepthBuffer& depth, int W, int H,
                   const ProjectionOptions& o) {
  Claims c;
  c.all = UnionOfKeptRois(frames, W, H);
  c.claim.assign(static_cast<std::size_t>(c.all.w) * c.all.h, kNoDepth);
  c.claimant.assign(c.claim.size(), -1);
  for (std::size_t n = 0; n < frames.size(); ++n) {
    const LandmarkFrame& lf = frames[n];
    if (!lf.kept) continue;
    for (int y = 0; y < lf.roi.h; ++y) {
      for (int x = 0; x < lf.roi.w; ++x) {
        const std::size_t r = static_cast<std::size_t>(y) * lf.roi.w + x;
        if (lf.mask.pixels[r] != 1) continue;
        const std::size_t j = c.all.Index(lf.roi.x0 + x, lf.roi.y0 + y);
        // A mask that only fills this pixel (no splat of its own) while the map shows
        // something behind it yields to one whose surface is seen here.
        float key = lf.depth[r];
        if (lf.own[r] == kNoDepth &&
            depth.at(lf.roi.x0 + x, lf.roi.y0 + y) > key + DepthTolerance(key, o)) {
          key += kNotSeenHere;
        }
        if (key < c.claim[j]) {
          c.claim[j] = key;
          c.claimant[j] = static_cast<int>(n);
        }
      }
    }
  }
  // A cut pixel goes back to its landmark (the nearest such) where no landmark's mask holds it
  // and the nearer surface is only another landmark's splat: splats reach past the outline
  // that the landmark's mask draws, and beside a thin pole the one behind is what is seen
  // (simulated drive 1: the tree 2 m behind a 6 cm sign post lost a strip beside the post).
  // It also goes back where a nearer mask holds it only by its splats and hull (none of that
  // landmark's points falls in the pixel, nor its stem) while one of this landmark's points
  // does: seen through the gaps of a sparse crown (drive 1: a tree 4 m behind another's
  // branches lost 1400 true pixels to it).
  // Such back claims are stored in claimant as -2 - n, beside the masks' claims n >= 0.
  for (std::size_t n = 0; n < frames.size(); ++n) {
    const LandmarkFrame& lf = frames[n];
    if (!lf.kept) continue;
    for (const std::uint32_t r : lf.cut) {
      const int u = lf.roi.x0 + static_cast<int>(r % lf.roi.w);
      const int v = lf.roi.y0 + static_cast<int>(r / lf.roi.w);
      const std::size_t j = c.all.Index(u, v);
      const int holder = c.claimant[j];
      if (holder >= 0) {
        const LandmarkFrame& h = frames[static_cast<std::size_t>(holder)];
        if (!(lf.shown[r] & kCentreShown) || h.shown[h.roi.Index(u, v)]) continue;
      }
      float other = kNoDepth;  // the nearest other landmark's own depth here
      for (std::size_t m = 0; m < frames.size(); ++m) {
        const LandmarkFrame& b = frames[m];
        if (m == n || !b.kept || !b.roi.Contains(u, v)) continue;
        other = std::min(other, b.own[b.roi.Index(u, v)]);
      }
      if (other == kNoDepth || depth.at(u, v) < other - DepthTolerance(other, o)) continue;
      if (holder >= 0 || lf.depth[r] < c.claim[j]) {
        c.claim[j] = lf.depth[r];
        c.claimant[j] = -2 - static_cast<int>(n);
      }
    }
  }
  return c;
}

// frames[n]'s instance: its mask without the pixels another landmark claimed; none when what
// is left is below min_area_px.
std::optional<InstanceMask> InstanceFromClaims(LandmarkFrame& lf, int n, const Claims& claims,
                                               const LandmarkScene& scene, int W, int H,
                                               const ProjectionOptions& o) {
  BinaryMask& mask = lf.mask;
  for (int y = 0; y < lf.roi.h; ++y) {
    for (int x = 0; x < lf.roi.w; ++x) {
      const std::size_t r = static_cast<std::size_t>(y) * lf.roi.w + x;
      if (!mask.pixels[r]) continue;
      const std::size_t j = claims.all.Index(lf.roi.x0 + x, lf.roi.y0 + y);
      const int owner = mask.pixels[r] == kCutPixel ? -2 - claims.claimant[j] : claims.claimant[j];
      const bool mine = owner == n;
      mask.pixels[r] = mine ? 1 : 0;
    }
  }
  const std::int64_t area = mask.Area();
  if (area < o.min_area_px) return std::nullopt;
  const PixelBox local = mask.Box();
  InstanceMask inst;
  inst.landmark_index = lf.k;
  inst.landmark_id = scene.landmarks[static_cast<std::size_t>(lf.k)].id;
  inst.box = {lf.roi.x0 + local.x, lf.roi.y0 + local.y, local.w, local.h};
  inst.mask = BinaryMask(local.w, local.h);
  for (int y = 0; y < local.h; ++y) {
    const std::uint8_t* src = mask.pixels.data() + static_cast<std::size_t>(local.y + y) * mask.width + local.x;
    std::copy(src, src + local.w, inst.mask.pixels.begin() + static_cast<std::ptrdiff_t>(y) * local.w);
  }
  inst.area = area;
  std::vector<float> ranges, depths;
  for (std::size_t i = 0; i < lf.points.size(); ++i) {
    if (!lf.visible[i]) continue;
    const ProjectedPoint& q = lf.points[i];
    ranges.push_back(q.depth * std::sqrt(1.0f + q.x * q.x + q.y * q.y));
    depths.push_back(q.depth);
  }
  inst.distance_m = Median(ranges);
  inst.depth_m = Median(depths);
  inst.visible_points = lf.visible_points;
  inst.image_points = lf.image_points;
  inst.visible_fraction = static_cast<double>(lf.visible_points) / lf.image_points;
  const bool at_border = inst.box.x == 0 || inst.box.y == 0 || inst.box.x + inst.box.w == W ||
                         inst.box.y + inst.box.h == H;
  inst.truncated = at_border && lf.image_points < static_cast<int>(lf.points.size());
  return inst;
}

}  // namespace

BinaryMask InstanceMask::FullMask(int width, int height) const {
  BinaryMask full(width, height);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      if (mask.at(x, y)) full.set(box.x + x, box.y + y);
    }
  }
  return full;
}

FrameLabels LabelFrame(const LabelFrameInput& in, const ProjectionOptions& o) {
  FrameLabels result;
  const CameraModel& camera = in.camera;
  const int W = camera.width, H = camera.height;

  // 1. Depth buffer of the whole map.
  auto start = Clock::now();
  const CameraView map_view(camera, in.cam_from_map, o, 0.5 * o.max_splat_px + 1.0);
  result.depth = RenderDepth(in.map, map_view, o, in.keep_depth_centres, &result.depth_stats);
  result.timings.depth_ms = MillisecondsSince(start);

  // 2-3. Landmarks in view (hull shapes need their points just outside the image too):
  // visibility and candidate masks, independently per landmark.
  start = Clock::now();
  const CameraView view(camera, in.cam_from_map, o, 0.25 * std::max(W, H));
  std::vector<LandmarkFrame> frames;
  for (std::size_t k = 0; k < in.scene.clouds.size(); ++k) {
    const LandmarkCloud& cloud = in.scene.clouds[k];
    if (cloud.points.empty() || !view.BoxMayBeVisible(cloud.lo, cloud.hi)) continue;
    frames.emplace_back();
    frames.back().k = static_cast<int>(k);
  }
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t n = 0; n < frames.size(); ++n) {
    ProcessLandmark(frames[n], in.scene.clouds[static_cast<std::size_t>(frames[n].k)], view,
                    result.depth, o);
  }
  for (const LandmarkFrame& lf : frames) {
    if (lf.image_points == 0) {
      ++result.drops.not_in_image;
    } else if (!lf.kept) {
      ++result.drops.hidden;
    }
  }
  result.timings.landmarks_ms = MillisecondsSince(start);

  // 4. Overlaps: each pixel goes to the nearest landmark whose surface the map shows there,
  //    else to the nearest (ties: the earlier landmark), and cut pixels beside a nearer
  //    landmark's outline back to theirs.
  start = Clock::now();
  const Claims claims = ClaimPixels(frames, result.depth, W, H, o);
  // Each landmark's pixels that another one claimed go; what is left is its instance
  // (independent per landmark, so in parallel; kept in landmark order).
  std::vector<std::optional<InstanceMask>> instances(frames.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t n = 0; n < frames.size(); ++n) {
    if (!frames[n].kept) continue;
    instances[n] = InstanceFromClaims(frames[n], static_cast<int>(n), claims, in.scene, W, H, o);
  }
  for (std::size_t n = 0; n < frames.size(); ++n) {
    if (!frames[n].kept) continue;
    if (instances[n]) {
      result.instances.push_back(std::move(*instances[n]));
    } else {
      ++result.drops.small;
    }
  }
  result.timings.overlap_ms = MillisecondsSince(start);
  return result;
}

}  // namespace landmarker
