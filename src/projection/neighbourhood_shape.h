#pragma once
// The shape of a point's neighbourhood among a landmark's points: how many there are, their
// mean offset and the eigen decomposition of their covariance (ascending eigenvalues). Moments
// are taken about the point itself: offsets are small, so float sums do not cancel.
#include "landmarker/core/cube_grid.h"

#include <Eigen/Eigenvalues>

namespace landmarker {

struct NeighbourhoodShape {
  int count = 0;                                   ///< neighbours, the point included
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  ///< mean offset from the point [m]
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;  ///< of the covariance; set if count > 0
};

inline NeighbourhoodShape ShapeAround(const CubeGrid& grid, const Eigen::Vector3f& point,
                                      float radius) {
  NeighbourhoodShape shape;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  grid.ForEachNeighbour(point, radius, [&](std::uint32_t, const Eigen::Vector3f& d) {
    const Eigen::Vector3d e = d.cast<double>();
    ++shape.count;
    sum += e;
    outer += e * e.transpose();
  });
  if (shape.count == 0) return shape;
  shape.mean = sum / shape.count;
  const Eigen::Matrix3d cov = outer / shape.count - shape.mean * shape.mean.transpose();
  shape.eig.computeDirect(cov);
  return shape;
}

}  // namespace landmarker
