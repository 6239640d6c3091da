#include "landmarker/projection/depth_buffer.h"

#include <omp.h>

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

// The minima over the `radius` + 1 pixels ending (`before`) and starting (`after`) at each
// pixel of row y, along the columns (`vertical`) or the row; kNoDepth past the image's edge.
void WindowMinima(const std::vector<float>& src, int width, int height, int y, int radius,
                  bool vertical, std::vector<float>& before, std::vector<float>& after) {
  const float* row = src.data() + static_cast<std::size_t>(y) * width;
  std::copy(row, row + width, before.begin());
  std::copy(row, row + width, after.begin());
  for (int k = 1; k <= radius; ++k) {
    if (vertical) {
      if (y - k >= 0) {
        const float* r = row - static_cast<std::size_t>(k) * width;
        for (int x = 0; x < width; ++x) before[x] = std::min(before[x], r[x]);
      }
      if (y + k < height) {
        const float* r = row + static_cast<std::size_t>(k) * width;
        for (int x = 0; x < width; ++x) after[x] = std::min(after[x], r[x]);
      }
    } else {
      for (int x = k; x < width; ++x) before[x] = std::min(before[x], row[x - k]);
      for (int x = 0; x + k < width; ++x) after[x] = std::min(after[x], row[x + k]);
    }
  }
}

// One direction of FillDepthHoles, from `src` into `dst` (a copy of it): `before`/`after`
// include the pixel itself, which does not change the test (a minimum that includes d cannot
// be below d - tolerance because of d). Rows are independent, so they run in parallel.
void FillAlong(const std::vector<float>& src, std::vector<float>& dst, int width, int height,
               int radius, bool vertical, const ProjectionOptions& o) {
#pragma omp parallel
  {
    std::vector<float> before(static_cast<std::size_t>(width)), after(before.size());
#pragma omp for schedule(static)
    for (int y = 0; y < height; ++y) {
      WindowMinima(src, width, height, y, radius, vertical, before, after);
      float* d = dst.data() + static_cast<std::size_t>(y) * width;
      // Branch-free, so that the loop vectorises: with no depth on a side `enclosing` is
      // kNoDepth, and kNoDepth - kNoDepth is NaN, which fails every comparison.
      for (int x = 0; x < width; ++x) {
        const float enclosing = std::max(after[x], before[x]);
        const float nearest = std::min(after[x], before[x]);
        const float here = d[x];
        // A gap between scan lines lies within one surface, so the depths on both sides agree.
        // Between two different surfaces (a sign board above, a car below) the pixel may well
        // show what is behind them: filling it there cut the feet of far poles.
        const bool one_surface = nearest >= enclosing - DepthTolerance(enclosing, o);
        const bool behind = (here == kNoDepth) | (enclosing < here - DepthTolerance(here, o));
        d[x] = ((enclosing != kNoDepth) & one_surface & behind) ? enclosing : here;
      }
    }
  }
}

}  // namespace

void FillDepthHoles(DepthBuffer& buffer, int radius, const ProjectionOptions& options) {
  if (radius <= 0 || buffer.depth.empty()) return;
  std::vector<float> src = buffer.depth;
  FillAlong(src, buffer.depth, buffer.width, buffer.height, radius, /*vertical=*/true, options);
  src = buffer.depth;
  FillAlong(src, buffer.depth, buffer.width, buffer.height, radius, /*vertical=*/false, options);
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
    // The merge, by pixel ranges (after the loop's barrier: every buffer is complete). A
    // nested call may get fewer threads than asked for: their buffers stay empty.
    float* out = buffer.depth.data();
    float* out_centres = keep_centres ? buffer.centres.data() : nullptr;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < pixels; ++i) {
      for (std::size_t e = 0; e < extra_depth.size(); ++e) {
        if (extra_depth[e].empty()) continue;
        out[i] = std::min(out[i], extra_depth[e][i]);
        if (out_centres) out_centres[i] = std::min(out_centres[i], extra_centres[e][i]);
      }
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
