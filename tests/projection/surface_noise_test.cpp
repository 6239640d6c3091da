// Known-answer tests of the range-noise shell removal on landmark points: planes, lines and
// poles whose points carry noise, with the true surface known.
#include "landmarker/projection/surface_noise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace landmarker {
namespace {

// A 0.4 m square of the plane z = 0, one point every 2 cm.
std::vector<Eigen::Vector3f> PlaneGrid() {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 20; ++j) points.emplace_back(0.02f * i - 0.2f, 0.02f * j - 0.2f, 0.0f);
  }
  return points;
}

TEST(SurfaceNoise, APointOffAPlaneIsPulledBackAndThePlaneStays) {
  std::vector<Eigen::Vector3f> points = PlaneGrid();
  points.emplace_back(0.01f, 0.01f, 0.05f);  // 5 cm above the plane, 2.5 sigma of 2 cm noise
  const SurfaceNoiseResult r = SmoothSurfaceNoise(points);
  ASSERT_EQ(r.points.size(), points.size());
  // Its neighbourhood (~80 points) spreads ~6 mm across the plane: it is pulled to half that.
  EXPECT_LT(r.points.back().z(), 0.006f);
  EXPECT_GT(r.points.back().z(), 0.0f);
  EXPECT_FLOAT_EQ(r.points.back().x(), 0.01f);  // along the normal only
  EXPECT_FLOAT_EQ(r.points.back().y(), 0.01f);
  EXPECT_EQ(r.moved, 1u);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    EXPECT_EQ(r.points[i], points[i]) << "plane point " << i << " moved";
  }
}

TEST(SurfaceNoise, TheShellOfANoisyPoleComesOffAndItsRadiusStays) {
  // A pole of radius 0.135 m sampled 12 times over (the sweeps of a drive), each sample with
  // 2 cm range noise along the radius: the outermost samples make the outline.
  const double rho = 0.135, sigma = 0.02;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<Eigen::Vector3f> points;
  for (int pass = 0; pass < 12; ++pass) {
    for (int a = 0; a < 60; ++a) {
      for (int k = 0; k < 20; ++k) {
        const double angle = (a + 0.5 * (pass % 2)) * 2.0 * M_PI / 60.0;
        const double r = rho + noise(rng);
        points.emplace_back(r * std::cos(angle), r * std::sin(angle), 0.05 * k + 0.004 * pass);
      }
    }
  }
  const auto radial = [](const std::vector<Eigen::Vector3f>& ps, double q) {
    std::vector<double> r;
    for (const auto& p : ps) r.push_back(std::hypot(p.x(), p.y()));
    std::sort(r.begin(), r.end());
    return r[static_cast<std::size_t>(q * (r.size() - 1))];
  };
  const SurfaceNoiseResult out = SmoothSurfaceNoise(points);
  EXPECT_GT(out.moved, points.size() / 4);
  // The outline (99th percentile of the radius) was 2.3 sigma out; it comes in by more than
  // half of that, while the middle of the surface stays within 5 mm of the true radius.
  EXPECT_GT(radial(points, 0.99) - rho, 2.0 * sigma);
  EXPECT_LT(radial(out.points, 0.99) - rho, 1.0 * sigma);
  EXPECT_NEAR(radial(out.points, 0.5), rho, 0.005);
  EXPECT_GT(radial(out.points, 0.01), radial(points, 0.01));  // the inner shell comes in too
}

TEST(SurfaceNoise, LinesAndSparsePointsAreLeftAlone) {
  // A branch: a line of points with 1 cm of scatter across it and one 3 cm off (the scatter
  // is wider in one direction than in the other here and there, but it is no surface).
  std::vector<Eigen::Vector3f> line;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> jitter(-0.01f, 0.01f);
  for (int i = 0; i < 100; ++i) line.emplace_back(0.01f * i, jitter(rng), jitter(rng));
  line[50].z() = 0.03f;
  const SurfaceNoiseResult r = SmoothSurfaceNoise(line);
  EXPECT_EQ(r.moved, 0u);
  EXPECT_EQ(r.points, line);

  // Fewer than min_neighbours within the radius: nothing to fit.
  std::vector<Eigen::Vector3f> sparse;
  for (int i = 0; i < 10; ++i) sparse.emplace_back(0.3f * i, 0.0f, 0.01f * (i % 2));
  EXPECT_EQ(SmoothSurfaceNoise(sparse).moved, 0u);
}

TEST(SurfaceNoise, RadiusZeroKeepsThePointsAndTheResultIsDeterministic) {
  std::vector<Eigen::Vector3f> points = PlaneGrid();
  points.emplace_back(0.0f, 0.0f, 0.04f);
  SurfaceNoiseOptions off;
  off.radius_m = 0.0;
  const SurfaceNoiseResult none = SmoothSurfaceNoise(points, off);
  EXPECT_EQ(none.moved, 0u);
  EXPECT_EQ(none.points, points);
  EXPECT_EQ(SmoothSurfaceNoise(points).points, SmoothSurfaceNoise(points).points);
  EXPECT_TRUE(SmoothSurfaceNoise({}).points.empty());
}

TEST(SurfaceNoise, NoPointMovesFurtherThanTheLimit) {
  std::vector<Eigen::Vector3f> points = PlaneGrid();
  points.emplace_back(0.0f, 0.0f, 0.06f);  // ~50 plane points within the radius, 6 cm off
  SurfaceNoiseOptions o;
  o.max_shift_m = 0.02;
  const SurfaceNoiseResult r = SmoothSurfaceNoise(points, o);
  EXPECT_NEAR(r.points.back().z(), 0.04f, 1e-5f);
}

}  // namespace
}  // namespace landmarker
