// Known answers for the ray-casting primitives and the BVH: hit points lie on the surface, exact
// distances match closed forms and dense sampling, the BVH agrees with brute force.
#include "landmarker/sim/bvh.h"
#include "landmarker/sim/geometry.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace landmarker::sim {
namespace {

Eigen::Matrix3d RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

std::vector<Shape> RandomShapes(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> u(-10, 10), size(0.1, 2.0);
  std::vector<Shape> shapes;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    switch (i % 4) {
      case 0: shapes.push_back(MakeTriangle(c, c + Eigen::Vector3d(size(rng), 0, 0.3), c + Eigen::Vector3d(0.2, size(rng), size(rng)), i)); break;
      case 1: shapes.push_back(MakeBox(c, RandomRotation(rng), Eigen::Vector3d(size(rng), size(rng), size(rng)), i)); break;
      case 2: shapes.push_back(MakeCylinder(c, c + RandomRotation(rng).col(0) * 3 * size(rng), 0.5 * size(rng), i)); break;
      case 3: shapes.push_back(MakeEllipsoid(c, RandomRotation(rng), Eigen::Vector3d(size(rng), size(rng), size(rng)), i)); break;
    }
  }
  return shapes;
}

Ray RandomRay(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-15, 15);
  std::normal_distribution<double> n;
  Ray ray;
  ray.origin = Eigen::Vector3d(u(rng), u(rng), u(rng));
  ray.direction = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  return ray;
}

TEST(SimGeometry, HitPointsLieOnTheSurface) {
  std::mt19937_64 rng(7);
  const auto shapes = RandomShapes(rng, 200);
  int hits = 0;
  for (int k = 0; k < 20000; ++k) {
    Ray ray = RandomRay(rng);
    const Shape& s = shapes[static_cast<std::size_t>(k % 200)];
    // Aim near the shape so that most rays hit it.
    Eigen::Vector3d lo, hi;
    ShapeBounds(s, lo, hi);
    std::uniform_real_distribution<double> f(0, 1);
    const Eigen::Vector3d target = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(f(rng), f(rng), f(rng)));
    ray.direction = (target - ray.origin).normalized();
    const double t = IntersectShape(s, ray, 0.0, 1e9);
    if (t == kNoHit) continue;
    ++hits;
    const Eigen::Vector3d p = ray.origin + t * ray.direction;
    EXPECT_NEAR(SignedDistance(s, p), 0.0, 1e-9) << "shape type " << static_cast<int>(s.type);
  }
  EXPECT_GT(hits, 5000);
}

TEST(SimGeometry, KnownDistances) {
  const Shape box = MakeBox(Eigen::Vector3d(1, 2, 3), Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 2, 3), 0);
  EXPECT_DOUBLE_EQ(SignedDistance(box, Eigen::Vector3d(1, 2, 3)), -1.0);
  EXPECT_DOUBLE_EQ(SignedDistance(box, Eigen::Vector3d(5, 2, 3)), 3.0);
  EXPECT_NEAR(SignedDistance(box, Eigen::Vector3d(3, 5, 3)), std::sqrt(2.0), 1e-12);
  const Shape cylinder = MakeCylinder(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 4), 0.5, 0);
  EXPECT_DOUBLE_EQ(SignedDistance(cylinder, Eigen::Vector3d(2, 0, 1)), 1.5);
  EXPECT_DOUBLE_EQ(SignedDistance(cylinder, Eigen::Vector3d(0, 0, 5)), 1.0);
  EXPECT_DOUBLE_EQ(SignedDistance(cylinder, Eigen::Vector3d(0.1, 0, 2)), -0.4);
  const Shape sphere = MakeEllipsoid(Eigen::Vector3d(1, 1, 1), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Constant(2), 0);
  EXPECT_NEAR(SignedDistance(sphere, Eigen::Vector3d(1, 1, 5)), 2.0, 1e-12);
  EXPECT_NEAR(SignedDistance(sphere, Eigen::Vector3d(1, 1.5, 1)), -1.5, 1e-12);
  // Ray into the cylinder side along x from far away hits at x = -0.5.
  Ray ray;
  ray.origin = Eigen::Vector3d(-10, 0, 1);
  ray.direction = Eigen::Vector3d::UnitX();
  EXPECT_NEAR(IntersectShape(cylinder, ray, 0, 100), 9.5, 1e-12);
}

TEST(SimGeometry, EllipsoidDistanceMatchesDenseSampling) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-4, 4);
  const Eigen::Vector3d axes(2.0, 1.0, 0.6);
  // Dense surface samples (parametric), then the nearest one bounds the exact distance.
  std::vector<Eigen::Vector3d> samples;
  for (int i = 0; i <= 400; ++i) {
    for (int j = 0; j < 800; ++j) {
      const double th = M_PI * i / 400.0, ph = 2 * M_PI * j / 800.0;
      samples.emplace_back(axes.x() * std::sin(th) * std::cos(ph), axes.y() * std::sin(th) * std::sin(ph),
                           axes.z() * std::cos(th));
    }
  }
  for (int k = 0; k < 30; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    Eigen::Vector3d closest;
    const double d = DistanceToEllipsoidSurface(axes, p, &closest);
    double brute = 1e9;
    for (const auto& s : samples) brute = std::min(brute, (s - p).norm());
    EXPECT_LE(d, brute + 1e-9);
    EXPECT_NEAR(d, brute, 0.01);
    EXPECT_NEAR((closest - p).norm(), d, 1e-9);
    EXPECT_NEAR(closest.cwiseQuotient(axes).squaredNorm(), 1.0, 1e-9);
  }
}

TEST(SimBvh, AgreesWithBruteForce) {
  std::mt19937_64 rng(11);
  const auto shapes = RandomShapes(rng, 600);
  const Bvh bvh(shapes);
  EXPECT_GT(bvh.node_count(), 100u);
  int hits = 0;
  for (int k = 0; k < 5000; ++k) {
    const Ray ray = RandomRay(rng);
    double best = kNoHit;
    int best_shape = -1;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const double t = IntersectShape(shapes[i], ray, 0.0, 50.0);
      if (t < best) best = t, best_shape = static_cast<int>(i);
    }
    const RayHit hit = bvh.Cast(ray, 0.0, 50.0);
    ASSERT_EQ(hit.shape, best_shape) << "ray " << k;
    if (best_shape >= 0) {
      EXPECT_DOUBLE_EQ(hit.t, best);
      ++hits;
    }
  }
  EXPECT_GT(hits, 1000);
}

}  // namespace
}  // namespace landmarker::sim
