#include "landmarker/segmentation/cluster_geometry.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {

// With a cell edge that is not a power of two, x * (1 / edge) and x / edge can fall on
// different sides of a cell edge: x = -175 and edge 0.7 give cell -250 by the first and -251 by
// the second. Points were keyed by the first and queries used the second, so a ring query
// whose square ends in cell -251 missed a point lying on its rim.
TEST(MapContext, PointOnACellEdgeIsFoundByARingQuery) {
  ClusterGeometryOptions options;
  options.ground_cell = 0.7;
  const std::vector<Eigen::Vector3f> points = {Eigen::Vector3f(-175.0f, 0.0f, 0.0f)};
  const MapContext context(points, {}, options);
  // The disc's square spans x in [-176, -175]: cells -252 and -251 under the queries' rule.
  EXPECT_EQ(context.CountInRing(Eigen::Vector2d(-175.5, 0.0), 0.0, 0.5, -1.0, 1.0), 1u);
  EXPECT_EQ(context.CountInRing(Eigen::Vector2d(-175.5, 0.0), 0.0, 0.49, -1.0, 1.0), 0u);
}

}  // namespace
}  // namespace landmarker
