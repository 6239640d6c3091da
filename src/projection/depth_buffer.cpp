#include "landmarker/projection/depth_buffer.h"

#include <omp.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace landmarker {
namespace {

struct Target {
  float* depth;
  float* centres;  // may be null
  int width, height;
};

void DrawCell(const MapIndex& map, const MapCell& cell, const CameraView& view,
              const ProjectionOptions& options, const Target& target, std::size_t& drawn) {
  const float focal = view.focal();
  ProjectedPoint p;
  for (std::uint32_t i = cell.begin; i < cell.end; ++i) {
    if (!view.Project(map.points[i], p)) continue;
    const SplatSize splat =
        SplatOf(p, view.RotateToCamera(map.normal[i]), map.footprint[i], focal, options);
    int x0, x1, y0, y1;
    SplatSpan(p.u, splat.half_u, x0, x1);
    SplatSpan(p.v, splat.half_v, y0, y1);
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, target.width - 1);
    y1 = std::min(y1, target.height - 1);
    if (x0 > x1 || y0 > y1) continue;
    ++drawn;
    for (int y = y0; y <= y1; ++y) {
      float* row = target.depth + static_cast<std::size_t>(y) * target.width;
      for (int x = x0; x <= x1; ++x) row[x] = std::min(row[x], p.depth);
    }
    if (target.centres && view.InImage(p.u, p.v)) {
      const int cx = static_cast<int>(std::floor(p.u + 0.5f));
      const int cy = static_cast<int>(std::floor(p.v + 0.5f));
      float& c = target.centres[static_cast<std::size_t>(cy) * target.width + cx];
      c = std::min(c, p.depth);
    }
  }
}

// One direction of FillDepthHoles: `before`/`after` are the minima over the `radius` pixels
// before/after each pixel along the axis (each window includes the pixel itself, which does not
// change the test: a minimum that includes d cannot be below d - tolerance because of d).
void FillAlong(cv::Mat& depth, int radius, bool vertical, const ProjectionOptions& o) {
  const cv::Size size = vertical ? cv::Size(1, radius + 1) : cv::Size(radius + 1, 1);
  const cv::Mat kernel = cv::Mat::ones(size, CV_8U);
  const cv::Point last = vertical ? cv::Point(0, radius) : cv::Point(radius, 0);
  cv::Mat before, after;
  cv::erode(depth, before, kernel, last, 1, cv::BORDER_CONSTANT, cv::Scalar(kNoDepth));
  cv::erode(depth, after, kernel, cv::Point(0, 0), 1, cv::BORDER_CONSTANT, cv::Scalar(kNoDepth));
  for (int y = 0; y < depth.rows; ++y) {
    float* d = depth.ptr<float>(y);
    const float* b = before.ptr<float>(y);
    const float* a = after.ptr<float>(y);
    for (int x = 0; x < depth.cols; ++x) {
      const float enclosing = std::max(a[x], b[x]);
      if (enclosing == kNoDepth) continue;
      // A gap between scan lines lies within one surface, so the depths on both sides agree.
      // Between two different surfaces (a sign board above, a car below) the pixel may well
      // show what is behind them: filling it there cut the feet of far poles.
      if (std::min(a[x], b[x]) < enclosing - DepthTolerance(enclosing, o)) continue;
      if (d[x] == kNoDepth || enclosing < d[x] - DepthTolerance(d[x], o)) d[x] = enclosing;
    }
  }
}

}  // namespace

void FillDepthHoles(DepthBuffer& buffer, int radius, const ProjectionOptions& options) {
  if (radius <= 0 || buffer.depth.empty()) return;
  cv::Mat depth(buffer.height, buffer.width, CV_32F, buffer.depth.data());
  FillAlong(depth, radius, /*vertical=*/true, options);
  FillAlong(depth, radius, /*vertical=*/false, options);
}

DepthBuffer RenderDepth(const MapIndex& map, const CameraView& view,
                        const ProjectionOptions& options, bool keep_centres,
                        DepthRenderStats* stats) {
  DepthBuffer buffer;
  buffer.width = view.width();
  buffer.height = view.height();
  const std::size_t pixels = static_cast<std::size_t>(buffer.width) * buffer.height;
  buffer.depth.assign(pixels, kNoDepth);
  if (keep_centres) buffer.centres.assign(pixels, kNoDepth);

  std::vector<std::uint32_t> visible;
  std::size_t tested = 0;
  for (std::uint32_t c = 0; c < map.cells.size(); ++c) {
    const MapCell& cell = map.cells[c];
    if (!view.BoxMayBeVisible(cell.lo, cell.hi)) continue;
    visible.push_back(c);
    tested += cell.end - cell.begin;
  }

  const int threads = std::max(1, std::min(omp_get_max_threads(), static_cast<int>(visible.size() / 8 + 1)));
  // Thread 0 draws into the result; the others into their own buffers, merged by minimum.
  std::vector<std::vector<float>> extra_depth(static_cast<std::size_t>(threads - 1));
  std::vector<std::vector<float>> extra_centres(static_cast<std::size_t>(threads - 1));
  std::size_t drawn = 0;
#pragma omp parallel num_threads(threads) reduction(+ : drawn)
  {
    const int t = omp_get_thread_num();
    Target target{buffer.depth.data(), keep_centres ? buffer.centres.data() : nullptr,
                  buffer.width, buffer.height};
    if (t > 0) {
      auto& d = extra_depth[static_cast<std::size_t>(t - 1)];
      d.assign(pixels, kNoDepth);
      target.depth = d.data();
      if (keep_centres) {
        auto& c = extra_centres[static_cast<std::size_t>(t - 1)];
        c.assign(pixels, kNoDepth);
        target.centres = c.data();
      }
    }
    // Interleaved chunks balance near (dense, big splats) and far cells across threads.
#pragma omp for schedule(static, 16)
    for (std::size_t k = 0; k < visible.size(); ++k) {
      DrawCell(map, map.cells[visible[k]], view, options, target, drawn);
    }
  }
  for (std::size_t t = 0; t < extra_depth.size(); ++t) {
    const float* d = extra_depth[t].data();
    float* out = buffer.depth.data();
    for (std::size_t i = 0; i < pixels; ++i) out[i] = std::min(out[i], d[i]);
    if (keep_centres) {
      const float* c = extra_centres[t].data();
      float* oc = buffer.centres.data();
      for (std::size_t i = 0; i < pixels; ++i) oc[i] = std::min(oc[i], c[i]);
    }
  }
  FillDepthHoles(buffer, options.hole_fill_px, options);
  if (stats) {
    stats->cells_visited = visible.size();
    stats->points_tested = tested;
    stats->points_drawn = drawn;
  }
  return buffer;
}

}  // namespace landmarker
