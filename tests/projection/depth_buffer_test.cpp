// The culled, parallel depth buffer against a brute-force rendering of every point, the splat
// size rule, the map index's surface estimates (footprint, flat and linear voxels), and the
// distortion guard of CameraView.
#include "landmarker/projection/camera_view.h"
#include "landmarker/projection/depth_buffer.h"
#include "mini_world.h"

#include <omp.h>

#include <gtest/gtest.h>

#include <random>

namespace landmarker {
namespace {

// Random points around the camera in every direction, some beyond max range.
PointCloud RandomCloud(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> xy(-120.0f, 120.0f), z(-5.0f, 20.0f);
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) c.points.emplace_back(xy(rng), xy(rng), z(rng));
  return c;
}

// Every point projected without any culling, same splat rule.
DepthBuffer BruteForce(const PointCloud& cloud, const MapIndex& index, const CameraModel& camera,
                       const Eigen::Isometry3d& cam_from_map, const ProjectionOptions& o) {
  const CameraView view(camera, cam_from_map, o, 0.5 * o.max_splat_px + 1.0);
  DepthBuffer b;
  b.width = camera.width;
  b.height = camera.height;
  b.depth.assign(static_cast<std::size_t>(b.width) * b.height, kNoDepth);
  std::vector<float> footprint(cloud.size());
  std::vector<Eigen::Vector3f> normal(cloud.size());
  for (std::size_t k = 0; k < index.size(); ++k) {
    footprint[index.map_index[k]] = index.footprint[k];
    normal[index.map_index[k]] = index.normal[k];
  }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ProjectedPoint p;
    if (!view.Project(cloud.points[i], p)) continue;
    int x0, x1, y0, y1;
    const SplatSize splat = SplatOf(p, view.RotateToCamera(normal[i]), footprint[i], view.focal(), o);
    SplatSpan(p.u, splat.half_u, x0, x1);
    SplatSpan(p.v, splat.half_v, y0, y1);
    for (int y = std::max(y0, 0); y <= std::min(y1, b.height - 1); ++y) {
      for (int x = std::max(x0, 0); x <= std::min(x1, b.width - 1); ++x) {
        float& d = b.depth[static_cast<std::size_t>(y) * b.width + x];
        d = std::min(d, p.depth);
      }
    }
  }
  return b;
}

TEST(DepthBuffer, CulledRenderingEqualsBruteForce) {
  const PointCloud cloud = RandomCloud(200000, 3);
  ProjectionOptions o;
  o.max_range_m = 60.0;
  o.hole_fill_px = 0;  // the brute force has no hole filling
  const MapIndex index = BuildMapIndex(cloud, o);
  const CameraModel camera = test::KittiLikeCamera();
  for (double yaw : {0.0, 1.0, 2.5, -2.0}) {
    const Eigen::Isometry3d cam_from_map = test::ForwardCamera({3, -2, 1.6}, yaw);
    DepthRenderStats stats;
    const DepthBuffer fast = RenderDepth(index, CameraView(camera, cam_from_map, o, 0.5 * o.max_splat_px + 1.0), o,
                                         false, &stats);
    const DepthBuffer slow = BruteForce(cloud, index, camera, cam_from_map, o);
    EXPECT_EQ(fast.depth, slow.depth) << "yaw " << yaw;
    EXPECT_LT(stats.points_tested, cloud.size() / 3) << "culling should skip most of the map";
    EXPECT_GT(stats.points_drawn, 0u);
  }
}

TEST(DepthBuffer, ResultDoesNotDependOnThreadCount) {
  const PointCloud cloud = RandomCloud(100000, 11);
  const ProjectionOptions o;
  const MapIndex index = BuildMapIndex(cloud, o);
  const CameraModel camera = test::KittiLikeCamera();
  const CameraView view(camera, test::ForwardCamera({0, 0, 1.6}, 0.3), o, 13.0);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const DepthBuffer one = RenderDepth(index, view, o);
  omp_set_num_threads(std::max(2, threads));
  const DepthBuffer many = RenderDepth(index, view, o);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.depth, many.depth);
}

TEST(DepthBuffer, ANestedCallWithFewerThreadsThanAskedForGivesTheSameBuffer) {
  // Inside a parallel region the render gets one thread while omp_get_max_threads() may say
  // more: the buffers of the threads that never ran must not be merged.
  const PointCloud cloud = RandomCloud(50000, 5);
  const ProjectionOptions o;
  const MapIndex index = BuildMapIndex(cloud, o);
  const CameraView view(test::KittiLikeCamera(), test::ForwardCamera({0, 0, 1.6}, -0.4), o, 13.0);
  const DepthBuffer outside = RenderDepth(index, view, o);
  std::vector<DepthBuffer> inside(2);
#pragma omp parallel for num_threads(2)
  for (int n = 0; n < 2; ++n) inside[static_cast<std::size_t>(n)] = RenderDepth(index, view, o);
  for (const DepthBuffer& b : inside) EXPECT_EQ(b.depth, outside.depth);
}

// FillDepthHoles written out pixel by pixel, as its comment states the rule: vertical pass,
// then horizontal, each reading the buffer as it was before the pass.
void FillHolesByTheRule(DepthBuffer& b, int radius, const ProjectionOptions& o) {
  for (bool vertical : {true, false}) {
    const DepthBuffer src = b;
    for (int y = 0; y < b.height; ++y) {
      for (int x = 0; x < b.width; ++x) {
        float before = kNoDepth, after = kNoDepth;
        for (int k = 0; k <= radius; ++k) {
          const int xb = vertical ? x : x - k, yb = vertical ? y - k : y;
          const int xa = vertical ? x : x + k, ya = vertical ? y + k : y;
          if (xb >= 0 && yb >= 0) before = std::min(before, src.at(xb, yb));
          if (xa < b.width && ya < b.height) after = std::min(after, src.at(xa, ya));
        }
        const float enclosing = std::max(before, after), d = src.at(x, y);
        if (enclosing == kNoDepth) continue;
        if (std::min(before, after) < enclosing - DepthTolerance(enclosing, o)) continue;
        if (d == kNoDepth || enclosing < d - DepthTolerance(d, o)) {
          b.depth[static_cast<std::size_t>(y) * b.width + x] = enclosing;
        }
      }
    }
  }
}

TEST(DepthBuffer, HoleFillingFollowsItsRuleOnRandomBuffers) {
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<int> level(0, 5);
  const ProjectionOptions o;
  for (int trial = 0; trial < 4; ++trial) {
    DepthBuffer b;
    b.width = 97 + trial;
    b.height = 41;
    // Empty pixels and a few surfaces at different depths, in short runs (gaps, edges).
    for (int i = 0; i < b.width * b.height; ++i) {
      const int l = level(rng);
      b.depth.push_back(l == 0 ? kNoDepth : 5.0f * static_cast<float>(l));
    }
    DepthBuffer expected = b;
    FillHolesByTheRule(expected, 3 + trial, o);
    FillDepthHoles(b, 3 + trial, o);
    EXPECT_EQ(b.depth, expected.depth) << "trial " << trial;
  }
}

TEST(DepthBuffer, HoleFillingClosesScanLineGapsButKeepsSilhouettes) {
  // A near wall (depth 5) drawn as scan lines 4 px apart in front of a far wall (depth 30),
  // covering columns 10..29 only.
  DepthBuffer b;
  b.width = 40;
  b.height = 40;
  b.depth.assign(40 * 40, 30.0f);
  for (int y = 8; y < 32; y += 4) {
    for (int x = 10; x < 30; ++x) b.depth[static_cast<std::size_t>(y) * 40 + x] = 5.0f;
  }
  ProjectionOptions o;
  FillDepthHoles(b, 6, o);
  EXPECT_FLOAT_EQ(b.at(15, 10), 5.0f);  // between two lines: filled
  EXPECT_FLOAT_EQ(b.at(15, 27), 5.0f);
  EXPECT_FLOAT_EQ(b.at(15, 33), 30.0f);  // below the last line: nothing nearer below
  EXPECT_FLOAT_EQ(b.at(8, 10), 30.0f);   // left of the wall stays far
  EXPECT_FLOAT_EQ(b.at(31, 10), 30.0f);  // right of it too
  EXPECT_FLOAT_EQ(b.at(15, 2), 30.0f);
}

TEST(DepthBuffer, HoleFillingKeepsAPoleSeenBetweenTwoDifferentSurfaces) {
  // A far pole (depth 58, columns 14..16) seen between a sign board (56, rows 10..14) above
  // and a car (31, rows 20..30) below, in front of a far background (90). Both sides are
  // nearer than the pole, but they are two surfaces, not two scan lines of one: rows 15..19
  // are the pole's (filling them with the sign's depth cut the feet of far poles).
  DepthBuffer b;
  b.width = 30;
  b.height = 40;
  b.depth.assign(30 * 40, 90.0f);
  auto at = [&](int x, int y) -> float& { return b.depth[static_cast<std::size_t>(y) * 30 + x]; };
  for (int y = 0; y < 40; ++y) {
    for (int x = 14; x <= 16; ++x) at(x, y) = 58.0f;
  }
  for (int y = 10; y <= 14; ++y) {
    for (int x = 8; x <= 22; ++x) at(x, y) = 56.0f;
  }
  for (int y = 20; y <= 30; ++y) {
    for (int x = 0; x < 30; ++x) at(x, y) = 31.0f;
  }
  ProjectionOptions o;
  FillDepthHoles(b, 6, o);
  for (int y = 15; y <= 19; ++y) EXPECT_FLOAT_EQ(b.at(15, y), 58.0f) << y;
  // A gap between two scan lines of the car is still filled.
  at(5, 25) = 90.0f;
  FillDepthHoles(b, 6, o);
  EXPECT_FLOAT_EQ(b.at(5, 25), 31.0f);
}

TEST(DepthBuffer, SplatsShrinkWithDepthAndForeshortening) {
  ProjectionOptions o;
  o.splat_scale = 1.0;
  ProjectedPoint p;
  p.depth = 10.0f;
  const Eigen::Vector3f facing(0, 0, -1), none = Eigen::Vector3f::Zero();
  // Facing the camera on the axis: a disc of diameter 0.1 m at 10 m is 7 px across.
  EXPECT_FLOAT_EQ(SplatOf(p, facing, 0.1f, 700.0f, o).half_u, 3.5f);
  EXPECT_FLOAT_EQ(SplatOf(p, none, 0.1f, 700.0f, o).half_v, 3.5f);
  p.depth = 100.0f;
  EXPECT_FLOAT_EQ(SplatOf(p, none, 0.1f, 700.0f, o).half_u, 0.5f);  // at least a pixel
  p.depth = 0.5f;
  EXPECT_FLOAT_EQ(SplatOf(p, none, 0.1f, 700.0f, o).half_u, 0.5f * o.max_splat_px);
  // The road 10 m ahead of a camera 1.65 m above it: full width, height squeezed by y/z.
  p.depth = 10.0f;
  p.x = 0.0f;
  p.y = 0.165f;
  const SplatSize road = SplatOf(p, Eigen::Vector3f(0, -1, 0), 0.1f, 700.0f, o);
  EXPECT_FLOAT_EQ(road.half_u, 3.5f);
  EXPECT_NEAR(road.half_v, 3.5f * 0.165f, 0.01f);
  int x0, x1;
  SplatSpan(10.0f, 1.5f, x0, x1);
  EXPECT_EQ(x0, 9);
  EXPECT_EQ(x1, 11);
  SplatSpan(10.4f, 0.5f, x0, x1);
  EXPECT_EQ(x0, x1);
  EXPECT_EQ(x0, 10);
}

TEST(DepthBuffer, FootprintFollowsDensity) {
  // A plane sampled every 5 cm next to one sampled every 20 cm.
  PointCloud c;
  for (float x = 0; x < 4; x += 0.05f) {
    for (float y = 0; y < 4; y += 0.05f) c.points.emplace_back(x, y, 0.0f);
  }
  for (float x = 10; x < 14; x += 0.2f) {
    for (float y = 0; y < 4; y += 0.2f) c.points.emplace_back(x, y, 0.0f);
  }
  ProjectionOptions o;
  o.footprint_voxel_m = 1.0;
  const SurfaceEstimate s = EstimateSurfaces(c.points, o);
  EXPECT_NEAR(s.footprint.front(), 0.05, 0.01);
  EXPECT_NEAR(s.footprint.back(), 0.2, 0.03);
  EXPECT_NEAR(std::abs(s.normal.front().z()), 1.0, 1e-3);  // a horizontal plane
  o.footprint_m = 0.3;
  EXPECT_FLOAT_EQ(EstimateSurfaces(c.points, o).footprint.front(), 0.3f);
}

TEST(DepthBuffer, AStripOfPointsIsFlatAndLinearAPlaneFlatOnly) {
  // One side of a thin branch: points 2.5 cm apart in a strip 4 mm wide, flat as a plane is.
  // Only the strip's points lie along a line (growth passes such voxels: landmark_growth.h).
  PointCloud c;
  const Eigen::Vector3f along = Eigen::Vector3f(1.0f, 0.2f, 0.1f).normalized();
  const Eigen::Vector3f across = along.cross(Eigen::Vector3f::UnitZ()).normalized();
  for (int k = 0; k < 19; ++k) {
    c.points.push_back(Eigen::Vector3f(0.1f, 0.1f, 0.1f) + 0.025f * k * along +
                       (k % 2 == 0 ? 0.002f : -0.002f) * across);
  }
  const std::size_t strip = c.points.size();
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) c.points.emplace_back(3.0f + 0.05f * i, 0.05f, 0.05f * j);
  }
  const SurfaceEstimate s = EstimateSurfaces(c.points, ProjectionOptions{});
  std::size_t plane_linear = 0;
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    EXPECT_GT(s.normal[i].squaredNorm(), 0.0f) << i;
    if (i < strip) {
      EXPECT_EQ(s.linear[i], 1) << i;
    } else {
      plane_linear += s.linear[i];
    }
  }
  // A voxel that holds only a thin slice of the plane's edge is a line as well.
  EXPECT_LE(plane_linear, (c.points.size() - strip) / 10);
}

TEST(CameraView, DistortionIsNotAppliedFarOutsideTheFieldOfView) {
  CameraModel camera = test::KittiLikeCamera();
  camera.distortion = {-0.35, 0.05, 0.0, 0.0, 0.0};  // strong barrel
  const Eigen::Isometry3d cam_from_map = Eigen::Isometry3d::Identity();
  const ProjectionOptions o;
  const CameraView view(camera, cam_from_map, o, 0.0);
  // 63 deg off axis (normalised radius 2): the raw polynomial folds it back into the image.
  const Eigen::Vector3d far_side(2.0, 0.1, 1.0);
  const auto raw = camera.Project(far_side);
  ASSERT_TRUE(raw.has_value());
  EXPECT_TRUE(camera.Contains(*raw)) << "the test point should fold back into the image";
  ProjectedPoint p;
  EXPECT_FALSE(view.Project(far_side.cast<float>(), p));
  // A point well inside the field of view projects as CameraModel does.
  const Eigen::Vector3d inside(0.3, -0.1, 1.0);
  ASSERT_TRUE(view.Project(inside.cast<float>(), p));
  const auto expected = camera.Project(inside);
  EXPECT_NEAR(p.u, expected->x(), 1e-3);
  EXPECT_NEAR(p.v, expected->y(), 1e-3);
}

TEST(CameraView, NormalisedFromPixelInvertsProjection) {
  CameraModel camera = test::KittiLikeCamera();
  camera.distortion = {-0.2, 0.05, 0.001, -0.002, 0.0};
  const Eigen::Vector3d point(0.4, 0.2, 1.0);
  const auto pixel = camera.Project(point);
  ASSERT_TRUE(pixel.has_value());
  const Eigen::Vector2d n = NormalisedFromPixel(camera, *pixel);
  EXPECT_NEAR(n.x(), 0.4, 1e-6);
  EXPECT_NEAR(n.y(), 0.2, 1e-6);
}

}  // namespace
}  // namespace landmarker
