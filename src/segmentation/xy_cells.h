#pragma once
// Keys of square xy cells ordered by (x, y), so the cells of one x column that overlap a y
// interval form one contiguous key range (private to segmentation): the sorted cell lists of
// the map context, column extraction and shaft continuation look up discs with it.

#include "landmarker/core/cell_key.h"

#include <Eigen/Core>

#include <cstdint>

namespace landmarker::seg {

constexpr std::int64_t kXyCellBias = std::int64_t{1} << 30;  // keeps cell coordinates positive

inline std::uint64_t XyCellKey(std::int64_t ix, std::int64_t iy) {
  return (static_cast<std::uint64_t>(ix + kXyCellBias) << 32) |
         static_cast<std::uint64_t>(iy + kXyCellBias);
}

/// The y coordinate of the cell with key `key`.
inline std::int64_t XyCellY(std::uint64_t key) {
  return static_cast<std::int64_t>(key & 0xffffffffu) - kXyCellBias;
}

/// The key of the cell of edge `edge` [m] holding (x, y).
inline std::uint64_t XyCellKeyOf(double x, double y, double edge) {
  return XyCellKey(CellOf(x, edge), CellOf(y, edge));
}

/// Calls f(ix, first_key, last_key) for every x column of the cells of edge `edge` [m] that
/// overlap the square around the disc (xy, radius), in ascending x.
template <class F>
void ForEachXyColumn(const Eigen::Vector2d& xy, double radius, double edge, F&& f) {
  const std::int64_t y0 = CellOf(xy.y() - radius, edge), y1 = CellOf(xy.y() + radius, edge);
  for (std::int64_t ix = CellOf(xy.x() - radius, edge); ix <= CellOf(xy.x() + radius, edge); ++ix) {
    f(ix, XyCellKey(ix, y0), XyCellKey(ix, y1));
  }
}

}  // namespace landmarker::seg
