// Known answers of the stem circle refitted along the LiDAR's rays: a thin pole scanned from a
// passing car, with range noise along each ray, gets its true radius and centre back (the fit
// to distances from the centre comes out thin); without origins, or with too few, the circle
// stays as it was.
#include "landmarker/features/stem_circle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace landmarker {
namespace {

const Eigen::Vector2d kCentre(12.0, 3.0);

struct Scan {
  std::vector<Eigen::Vector2d> points, origins;
};

// A circle of `radius` at kCentre seen from six places along y = 0.3 (x = 0..10 m), rays every
// `step_deg`, each point moved along its ray by Gaussian range noise of `noise` m.
Scan ScanPole(double radius, double noise, double step_deg = 0.05, std::uint64_t seed = 5) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> range_noise(0.0, noise);
  Scan s;
  for (double x = 0.0; x <= 10.0; x += 2.0) {
    const Eigen::Vector2d origin(x, 0.3);
    const Eigen::Vector2d to_centre = kCentre - origin;
    const double bearing = std::atan2(to_centre.y(), to_centre.x());
    for (double a = -3.0; a <= 3.0; a += step_deg) {
      const double t = bearing + a * M_PI / 180.0;
      const Eigen::Vector2d d(std::cos(t), std::sin(t));
      const double along = d.dot(to_centre);
      const double disc = along * along - to_centre.squaredNorm() + radius * radius;
      if (disc <= 0.0) continue;
      const double range = along - std::sqrt(disc) + range_noise(rng);
      s.points.push_back(origin + range * d);
      s.origins.push_back(origin);
    }
  }
  return s;
}

TEST(StemCircleAlongRays, RangeNoiseOnAThinPoleLeavesItsRadiusAndCentre) {
  // Ten drives past a 0.135 m pole with 2 cm of range noise (about 740 points each).
  double geometric_sum = 0.0, along_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Scan s = ScanPole(0.0675, 0.02, 0.01, seed);
    const StemCircle geometric = FitStemCircle(s.points);
    ASSERT_TRUE(geometric.valid);
    const StemCircle along = RefitStemCircleAlongRays(s.points, s.origins, geometric);
    ASSERT_TRUE(along.valid);
    EXPECT_NEAR(along.diameter, 0.135, 0.006) << "seed " << seed;
    EXPECT_LT((along.centre - kCentre).norm(), 0.005) << "seed " << seed;
    EXPECT_NEAR(along.rms, 0.02, 0.005) << "the range residuals are the range noise";
    EXPECT_EQ(along.inliers, geometric.inliers);
    EXPECT_EQ(along.arc_deg, geometric.arc_deg);
    geometric_sum += geometric.diameter;
    along_sum += along.diameter;
  }
  // The control: the distance-to-centre fit is 10 % thin under this noise; the refit is not.
  EXPECT_LT(geometric_sum / 10.0, 0.92 * 0.135);
  EXPECT_NEAR(along_sum / 10.0, 0.135, 0.0015);
}

TEST(StemCircleAlongRays, ATrunkWithoutNoiseKeepsItsCircle) {
  const Scan s = ScanPole(0.2, 0.0);
  const StemCircle geometric = FitStemCircle(s.points);
  ASSERT_TRUE(geometric.valid);
  const StemCircle along = RefitStemCircleAlongRays(s.points, s.origins, geometric);
  EXPECT_NEAR(along.diameter, 0.4, 1e-4);
  EXPECT_LT((along.centre - kCentre).norm(), 1e-4);
}

TEST(StemCircleAlongRays, WithoutOriginsTheCircleStaysAsItWas) {
  Scan s = ScanPole(0.0675, 0.02);
  const StemCircle geometric = FitStemCircle(s.points);
  ASSERT_TRUE(geometric.valid);
  const auto same = [&](const StemCircle& c) {
    return c.valid && c.diameter == geometric.diameter && c.centre == geometric.centre && c.rms == geometric.rms;
  };
  EXPECT_TRUE(same(RefitStemCircleAlongRays(s.points, {}, geometric))) << "no origins";
  // Origins known for too few points (min_inliers 6): nothing to refit on.
  for (std::size_t i = 5; i < s.origins.size(); ++i) s.origins[i] = Eigen::Vector2d::Constant(std::nan(""));
  EXPECT_TRUE(same(RefitStemCircleAlongRays(s.points, s.origins, geometric))) << "5 origins";
  // Every point measured from inside the circle: no ray reaches it from outside.
  std::vector<Eigen::Vector2d> inside(s.points.size(), kCentre);
  EXPECT_TRUE(same(RefitStemCircleAlongRays(s.points, inside, geometric))) << "from inside";
  EXPECT_FALSE(RefitStemCircleAlongRays(s.points, s.origins, StemCircle{}).valid) << "invalid start";
}

}  // namespace
}  // namespace landmarker
