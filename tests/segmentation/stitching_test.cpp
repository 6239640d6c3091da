#include "landmarker/segmentation/stitching.h"

#include "scenes.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

namespace landmarker {
namespace {

/// Two fragments as index lists: `lower` points first, then `upper`.
struct TwoFragments {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::vector<std::uint32_t>> clusters;
};

TwoFragments Fragments(const std::vector<Eigen::Vector3f>& lower,
                       const std::vector<Eigen::Vector3f>& upper) {
  TwoFragments f;
  f.points = lower;
  f.points.insert(f.points.end(), upper.begin(), upper.end());
  f.clusters.resize(2);
  f.clusters[0].resize(lower.size());
  std::iota(f.clusters[0].begin(), f.clusters[0].end(), 0u);
  f.clusters[1].resize(upper.size());
  std::iota(f.clusters[1].begin(), f.clusters[1].end(), static_cast<std::uint32_t>(lower.size()));
  return f;
}

/// The shaft of a sign post from 0.2 to 1.0 m (above it the DoN threshold dropped the shaft).
std::vector<Eigen::Vector3f> Shaft() {
  std::vector<Eigen::Vector3f> shaft;
  test::AddCylinder(shaft, 0.0, 0.0, 0.04, 0.2, 1.0, 0.05, 8, 0.003, 1);
  return shaft;
}

/// A sign board `width` x `height` facing +y, centred `ahead` m in front of the shaft at
/// z_centre, with the shaft behind it.
std::vector<Eigen::Vector3f> Board(double width, double height, double ahead, double z_centre) {
  std::vector<Eigen::Vector3f> board;
  for (double x = -0.5 * width; x <= 0.5 * width + 1e-9; x += 0.03) {
    for (double z = -0.5 * height; z <= 0.5 * height + 1e-9; z += 0.03) {
      board.emplace_back(x, ahead, z_centre + z);
    }
  }
  test::AddCylinder(board, 0.0, 0.0, 0.04, z_centre - 0.5 * height, z_centre + 0.5 * height, 0.05,
                    8, 0.003, 2);
  return board;
}

// A post whose shaft lost its middle to the DoN threshold: the board above is wider than it is
// tall (not near-vertical), and is still joined to the shaft below it.
TEST(Stitching, ShaftJoinsTheSignBoardAboveIt) {
  const TwoFragments f = Fragments(Shaft(), Board(0.9, 0.6, 0.05, 1.9));
  StitchingOptions options;
  ASSERT_TRUE(options.any_shape_above);
  EXPECT_EQ(StitchClusters(f.points, f.clusters, options).size(), 1u);

  options.any_shape_above = false;  // the paper's rule: both fragments near-vertical
  EXPECT_EQ(StitchClusters(f.points, f.clusters, options).size(), 2u);
}

// The wider fragment above must still start right over the shaft: a board whose lowest points
// are 1 m to the side (an awning, a car roof ramp) is not joined, nor one beyond max_gap.
TEST(Stitching, WideFragmentAboveMustStartOverTheShaft) {
  std::vector<Eigen::Vector3f> aside = Board(0.9, 0.6, 0.05, 1.9);
  for (auto& p : aside) p.x() += 1.0f;
  const TwoFragments offset = Fragments(Shaft(), aside);
  EXPECT_EQ(StitchClusters(offset.points, offset.clusters).size(), 2u);

  const TwoFragments high = Fragments(Shaft(), Board(0.9, 0.6, 0.05, 3.2));  // gap 1.9 m > 1.5 m
  EXPECT_EQ(StitchClusters(high.points, high.clusters).size(), 2u);
}

// A wide fragment is never the lower one: a board does not pull a shaft fragment above it in.
TEST(Stitching, WideFragmentBelowIsNotJoined) {
  std::vector<Eigen::Vector3f> shaft_above;
  test::AddCylinder(shaft_above, 0.0, 0.0, 0.04, 2.4, 3.4, 0.05, 8, 0.003, 3);
  const TwoFragments f = Fragments(Board(0.9, 0.6, 0.05, 1.9), shaft_above);
  // The board is the lower cluster here, so only the upper may be any shape: apart.
  EXPECT_EQ(StitchClusters(f.points, f.clusters).size(), 2u);
}

}  // namespace
}  // namespace landmarker
