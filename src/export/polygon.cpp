#include "landmarker/export/polygon.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>

namespace landmarker {
namespace {

// Directions in image coordinates (y down): east, south, west, north.
constexpr std::array<int, 4> kDx = {1, 0, -1, 0};
constexpr std::array<int, 4> kDy = {0, 1, 0, -1};

struct Corner {
  int x, y;
  bool operator==(const Corner&) const = default;
};

// Boundary edges on the pixel-corner grid of a box, directed so the mask is on the right.
class EdgeGrid {
 public:
  EdgeGrid(int w, int h) : w_(w), out_(static_cast<std::size_t>(w + 1) * (h + 1), 0),
                           visited_(out_.size(), 0) {}
  void Add(int x, int y, int dir) { out_[Index(x, y)] |= static_cast<std::uint8_t>(1 << dir); }
  bool Has(int x, int y, int dir) const { return out_[Index(x, y)] & (1 << dir); }
  bool Visited(int x, int y, int dir) const { return visited_[Index(x, y)] & (1 << dir); }
  void Visit(int x, int y, int dir) { visited_[Index(x, y)] |= static_cast<std::uint8_t>(1 << dir); }

  // At a corner where two diagonal pixels meet there are two ways out; turning left keeps the
  // diagonal neighbours in one boundary, which makes components 8-connected.
  int Next(int x, int y, int arriving) const {
    const int left = (arriving + 3) % 4, straight = arriving, right = (arriving + 1) % 4;
    for (int d : {left, straight, right}) {
      if (Has(x, y, d)) return d;
    }
    return -1;  // cannot happen on a closed boundary
  }

 private:
  std::size_t Index(int x, int y) const { return static_cast<std::size_t>(y) * (w_ + 1) + x; }
  int w_;  // the grid has (w_ + 1) x (h + 1) corners
  std::vector<std::uint8_t> out_, visited_;
};

std::vector<Corner> TraceLoop(EdgeGrid& grid, Corner start, int start_dir) {
  std::vector<Corner> loop;
  Corner c = start;
  int dir = start_dir;
  do {
    grid.Visit(c.x, c.y, dir);
    loop.push_back(c);
    c = {c.x + kDx[dir], c.y + kDy[dir]};
    dir = grid.Next(c.x, c.y, dir);
  } while (!(c == start && dir == start_dir) && dir >= 0);
  return loop;
}

std::vector<Corner> DropCollinear(const std::vector<Corner>& loop) {
  std::vector<Corner> out;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Corner& a = loop[(i + n - 1) % n];
    const Corner& b = loop[i];
    const Corner& c = loop[(i + 1) % n];
    const long long cross = static_cast<long long>(b.x - a.x) * (c.y - b.y) -
                            static_cast<long long>(b.y - a.y) * (c.x - b.x);
    if (cross != 0) out.push_back(b);
  }
  return out;
}

long long TwiceSignedArea(const std::vector<Corner>& loop) {
  long long s = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Corner& a = loop[i];
    const Corner& b = loop[(i + 1) % loop.size()];
    s += static_cast<long long>(a.x) * b.y - static_cast<long long>(b.x) * a.y;
  }
  return s;
}

// 8-connected component labels (1-based) inside the box; 0 = background.
std::vector<int> LabelComponents(const BinaryMask& mask, const PixelBox& box) {
  std::vector<int> labels(static_cast<std::size_t>(box.w) * box.h, 0);
  auto inside = [&](int x, int y) { return mask.at(box.x + x, box.y + y) != 0; };
  int next = 0;
  std::queue<std::pair<int, int>> queue;
  for (int y = 0; y < box.h; ++y) {
    for (int x = 0; x < box.w; ++x) {
      if (!inside(x, y) || labels[static_cast<std::size_t>(y) * box.w + x]) continue;
      labels[static_cast<std::size_t>(y) * box.w + x] = ++next;
      queue.push({x, y});
      while (!queue.empty()) {
        auto [px, py] = queue.front();
        queue.pop();
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = px + dx, ny = py + dy;
            if (nx < 0 || ny < 0 || nx >= box.w || ny >= box.h || !inside(nx, ny)) continue;
            int& l = labels[static_cast<std::size_t>(ny) * box.w + nx];
            if (l) continue;
            l = next;
            queue.push({nx, ny});
          }
        }
      }
    }
  }
  return labels;
}

void Append(std::vector<double>& flat, const Corner& c, const PixelBox& box) {
  flat.push_back(c.x + box.x);
  flat.push_back(c.y + box.y);
}

// The first column whose centre is at or right of x, clamped to [0, width].
int ToColumn(double x, int width) {
  return static_cast<int>(std::clamp(std::ceil(x - 0.5), 0.0, static_cast<double>(width)));
}

}  // namespace

bool AllWithinPolygonRange(const std::vector<double>& flat) {
  return std::all_of(flat.begin(), flat.end(),
                     [](double v) { return std::isfinite(v) && std::abs(v) <= kMaxPolygonCoordinate; });
}

Polygons MaskToPolygons(const BinaryMask& mask) {
  const PixelBox box = mask.Box();
  if (box.empty()) return {};
  auto inside = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < box.w && y < box.h && mask.at(box.x + x, box.y + y) != 0;
  };
  EdgeGrid grid(box.w, box.h);
  for (int y = 0; y < box.h; ++y) {
    for (int x = 0; x < box.w; ++x) {
      if (!inside(x, y)) continue;
      if (!inside(x, y - 1)) grid.Add(x, y, 0);          // top edge, heading east
      if (!inside(x + 1, y)) grid.Add(x + 1, y, 1);      // right edge, heading south
      if (!inside(x, y + 1)) grid.Add(x + 1, y + 1, 2);  // bottom edge, heading west
      if (!inside(x - 1, y)) grid.Add(x, y + 1, 3);      // left edge, heading north
    }
  }
  const std::vector<int> labels = LabelComponents(mask, box);
  int components = 0;
  for (int l : labels) components = std::max(components, l);
  std::vector<std::vector<std::vector<Corner>>> outer(components + 1), holes(components + 1);

  // Every boundary edge starts at the corner of a mask pixel; scanning pixels in order finds all
  // loops deterministically.
  for (int y = 0; y < box.h; ++y) {
    for (int x = 0; x < box.w; ++x) {
      if (!inside(x, y)) continue;
      const int label = labels[static_cast<std::size_t>(y) * box.w + x];
      const std::array<std::pair<Corner, int>, 4> edges = {{{{x, y}, 0}, {{x + 1, y}, 1},
                                                            {{x + 1, y + 1}, 2}, {{x, y + 1}, 3}}};
      for (const auto& [corner, dir] : edges) {
        if (!grid.Has(corner.x, corner.y, dir) || grid.Visited(corner.x, corner.y, dir)) continue;
        std::vector<Corner> loop = DropCollinear(TraceLoop(grid, corner, dir));
        if (loop.size() < 3) continue;
        (TwiceSignedArea(loop) > 0 ? outer : holes)[label].push_back(std::move(loop));
      }
    }
  }

  Polygons polygons;
  for (int label = 1; label <= components; ++label) {
    for (std::size_t k = 0; k < outer[label].size(); ++k) {
      const auto& boundary = outer[label][k];
      std::vector<double> flat;
      for (const Corner& c : boundary) Append(flat, c, box);
      if (k == 0) {
        // Holes hang off the first vertex by an out-and-back bridge: the bridge is crossed twice
        // in opposite directions, so even-odd rasterisation ignores it.
        for (const auto& hole : holes[label]) {
          Append(flat, boundary[0], box);
          for (const Corner& c : hole) Append(flat, c, box);
          Append(flat, hole[0], box);
        }
      }
      polygons.push_back(std::move(flat));
    }
  }
  return polygons;
}

BinaryMask PolygonsToMask(const Polygons& polygons, int width, int height) {
  BinaryMask mask(width, height);
  std::vector<double> crossings;
  for (const auto& flat : polygons) {
    const std::size_t n = flat.size() / 2;
    if (n < 3 || !AllWithinPolygonRange(flat)) continue;
    for (int y = 0; y < height; ++y) {
      const double yc = y + 0.5;
      crossings.clear();
      for (std::size_t i = 0; i < n; ++i) {
        const double x0 = flat[2 * i], y0 = flat[2 * i + 1];
        const double x1 = flat[2 * ((i + 1) % n)], y1 = flat[2 * ((i + 1) % n) + 1];
        if ((y0 <= yc) == (y1 <= yc)) continue;  // half-open rule: no double count at vertices
        crossings.push_back(x0 + (yc - y0) * (x1 - x0) / (y1 - y0));
      }
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
        // Pixel x is inside when its centre x + 0.5 lies in [a, b). Clamped while still a
        // double: a crossing far outside the image does not fit an int.
        const int first = ToColumn(crossings[k], width);
        const int last = ToColumn(crossings[k + 1], width) - 1;
        for (int x = first; x <= last; ++x) mask.set(x, y);
      }
    }
  }
  return mask;
}

}  // namespace landmarker
