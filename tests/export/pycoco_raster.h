#pragma once
// An independent re-implementation, for tests only, of how pycocotools turns a polygon into a
// mask (cocoapi maskApi.c rleFrPoly): the outline is upsampled 5x and walked densely, every point
// where it crosses a pixel column's centre line becomes a run boundary, and runs alternate over the
// column-major order. Used to check that our polygons decode to exactly our masks in the tools
// people use (Detectron2, MMDetection and CVAT all rasterise through pycocotools). Also the
// decoder of compressed RLE strings (maskApi.c rleFrString), written from its description, not
// from our encoder.

#include "landmarker/export/mask.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace landmarker::test {

inline BinaryMask PycocoRasterize(const std::vector<double>& xy, int h, int w) {
  const std::size_t k = xy.size() / 2;
  const double scale = 5.0;
  std::vector<int> x(k + 1), y(k + 1);
  for (std::size_t j = 0; j < k; ++j) {
    x[j] = static_cast<int>(scale * xy[2 * j] + 0.5);
    y[j] = static_cast<int>(scale * xy[2 * j + 1] + 0.5);
  }
  x[k] = x[0];
  y[k] = y[0];
  std::vector<int> u, v;  // dense outline on the upsampled grid
  for (std::size_t j = 0; j < k; ++j) {
    int xs = x[j], xe = x[j + 1], ys = y[j], ye = y[j + 1];
    const int dx = std::abs(xe - xs), dy = std::abs(ys - ye);
    const bool flip = (dx >= dy && xs > xe) || (dx < dy && ys > ye);
    if (flip) {
      std::swap(xs, xe);
      std::swap(ys, ye);
    }
    if (dx >= dy) {
      const double s = dx == 0 ? 0.0 : static_cast<double>(ye - ys) / dx;
      for (int d = 0; d <= dx; ++d) {
        const int t = flip ? dx - d : d;
        u.push_back(t + xs);
        v.push_back(static_cast<int>(ys + s * t + 0.5));
      }
    } else {
      const double s = static_cast<double>(xe - xs) / dy;
      for (int d = 0; d <= dy; ++d) {
        const int t = flip ? dy - d : d;
        v.push_back(t + ys);
        u.push_back(static_cast<int>(xs + s * t + 0.5));
      }
    }
  }
  std::vector<unsigned> boundaries;  // column-major positions where inside/outside toggles
  for (std::size_t j = 1; j < u.size(); ++j) {
    if (u[j] == u[j - 1]) continue;
    double xd = u[j] < u[j - 1] ? u[j] : u[j] - 1;
    xd = (xd + 0.5) / scale - 0.5;
    if (std::floor(xd) != xd || xd < 0 || xd > w - 1) continue;
    double yd = std::min(v[j], v[j - 1]);
    yd = (yd + 0.5) / scale - 0.5;
    yd = std::ceil(std::clamp(yd, 0.0, static_cast<double>(h)));
    boundaries.push_back(static_cast<unsigned>(static_cast<int>(xd) * h + static_cast<int>(yd)));
  }
  boundaries.push_back(static_cast<unsigned>(h * w));
  std::sort(boundaries.begin(), boundaries.end());
  BinaryMask mask(w, h);
  unsigned previous = 0;
  bool inside = false;
  for (unsigned b : boundaries) {
    if (inside) {
      for (unsigned p = previous; p < b; ++p) mask.set(static_cast<int>(p / h), static_cast<int>(p % h));
    }
    inside = !inside;
    previous = b;
  }
  return mask;
}

/// Union over the polygons of one annotation, as pycocotools merges them.
inline BinaryMask PycocoRasterizeAll(const std::vector<std::vector<double>>& polygons, int h, int w) {
  BinaryMask out(w, h);
  for (const auto& p : polygons) {
    const BinaryMask m = PycocoRasterize(p, h, w);
    for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] |= m.pixels[i];
  }
  return out;
}

/// pycocotools' decoding of a compressed RLE string into an h x w mask: 5-bit groups (char - 48)
/// with a continuation bit 0x20 and the sign in 0x10 of the last group; from the third count on,
/// each value is a difference to the count two before. Runs alternate 0/1 from 0 over the
/// column-major pixel order. Empty when the string is malformed or the runs do not cover h * w.
inline std::optional<BinaryMask> PycocoDecodeRle(const std::string& s, int h, int w) {
  std::vector<std::int64_t> counts;
  std::size_t p = 0;
  while (p < s.size()) {
    std::int64_t x = 0;
    int k = 0;
    bool more = true;
    while (more) {
      if (p >= s.size() || k >= 12) return std::nullopt;
      const int c = static_cast<int>(static_cast<unsigned char>(s[p])) - 48;
      if (c < 0 || c > 63) return std::nullopt;
      x |= static_cast<std::int64_t>(c & 0x1f) << (5 * k);
      more = (c & 0x20) != 0;
      ++p;
      ++k;
      if (!more && (c & 0x10)) x |= -(std::int64_t{1} << (5 * k));
    }
    if (counts.size() > 2) x += counts[counts.size() - 2];
    counts.push_back(x);
  }
  const std::int64_t n = static_cast<std::int64_t>(h) * w;
  BinaryMask mask(w, h);
  std::int64_t at = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (counts[i] < 0 || at + counts[i] > n) return std::nullopt;
    if (i % 2 == 1) {
      for (std::int64_t q = at; q < at + counts[i]; ++q) {
        mask.set(static_cast<int>(q / h), static_cast<int>(q % h));
      }
    }
    at += counts[i];
  }
  if (at != n) return std::nullopt;
  return mask;
}

}  // namespace landmarker::test
