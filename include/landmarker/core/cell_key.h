#pragma once
// One 64-bit key per cubic cell of a grid, for hash maps and sorted cell lists of local
// neighbourhood searches: 21 bits per axis. Coordinates wrap modulo 2^21, so cells 2^21 apart
// share a key; the searches that use it test the distance of every point they find, and their
// clouds (a landmark, a cluster, a map) span far fewer cells than that. The map's voxel grid,
// which must never merge cells, has its own range-checked key (mapping/voxel_grid.h).

#include <Eigen/Core>

#include <cmath>
#include <cstdint>

namespace landmarker {

/// The index of the cell of edge `edge` [m] that holds coordinate `v` [m], computed in the
/// coordinates' own precision.
template <class T>
std::int64_t CellOf(T v, T edge) {
  return static_cast<std::int64_t>(std::floor(v / edge));
}

inline std::uint64_t CellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  const auto u = [](std::int64_t v) {
    return static_cast<std::uint64_t>(v + (std::int64_t{1} << 20)) & 0x1fffffu;
  };
  return (u(x) << 42) | (u(y) << 21) | u(z);
}

inline std::uint64_t CellKey(const Eigen::Vector3i& c) { return CellKey(c.x(), c.y(), c.z()); }

/// The key of the cell of edge `edge` [m] holding p, moved by (dx, dy, dz) cells.
template <class Scalar>
std::uint64_t CellKeyOf(const Eigen::Matrix<Scalar, 3, 1>& p, Scalar edge, int dx = 0, int dy = 0,
                        int dz = 0) {
  return CellKey(CellOf(p.x(), edge) + dx, CellOf(p.y(), edge) + dy, CellOf(p.z(), edge) + dz);
}

}  // namespace landmarker
