#include "landmarker/features/esf.h"

#include "synthetic_shapes.h"

#include <gtest/gtest.h>
#include <omp.h>
#include <pcl/features/esf.h>
#include <pcl/point_types.h>

#include <future>
#include <numeric>
#include <thread>

namespace landmarker {
namespace {

using Histogram = std::array<float, kEsfSize>;

double L1(const Histogram& a, const Histogram& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += std::abs(double(a[i]) - double(b[i]));
  return d;
}

Histogram PclEsf(const PointCloud& cloud) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr input(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : cloud.points) input->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::ESFEstimation<pcl::PointXYZ, pcl::ESFSignature640> esf;
  esf.setInputCloud(input);
  pcl::PointCloud<pcl::ESFSignature640> out;
  esf.compute(out);
  Histogram h{};
  EXPECT_EQ(out.size(), 1u);
  if (out.size() == 1) std::copy(out[0].histogram, out[0].histogram + kEsfSize, h.begin());
  return h;
}

TEST(Esf, HistogramIsNormalisedAndValid) {
  const EsfResult r = ComputeEsf(test::Cylinder(0.2, 3.0, 800, 1).points);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.triplets, 20000);
  EXPECT_GE(r.attempts, r.triplets);
  double sum = 0;
  for (float v : r.histogram) {
    EXPECT_GE(v, 0.0f);
    sum += v;
  }
  EXPECT_NEAR(sum, 1.0, 1e-5);
}

TEST(Esf, SameInputGivesIdenticalOutput) {
  const PointCloud cloud = test::Tree(2.0, 1.5, 1500, 7);
  const EsfResult a = ComputeEsf(cloud.points);
  const EsfResult b = ComputeEsf(cloud.points);
  EXPECT_EQ(a.histogram, b.histogram);
  EXPECT_EQ(a.attempts, b.attempts);
}

TEST(Esf, SeedChangesSamplesButNotTheDistribution) {
  const PointCloud cloud = test::Sphere(1.0, 1500, 3);
  EsfOptions other;
  other.seed = 12345;
  const EsfResult a = ComputeEsf(cloud.points);
  const EsfResult b = ComputeEsf(cloud.points, other);
  EXPECT_NE(a.histogram, b.histogram);
  EXPECT_LT(L1(a.histogram, b.histogram), 0.15);
}

TEST(Esf, IdenticalAcrossThreadsAndThreadCounts) {
  std::vector<PointCloud> clouds;
  for (int i = 0; i < 6; ++i) clouds.push_back(test::Cylinder(0.1 + 0.1 * i, 2.0 + i, 500 + 100 * i, i));
  auto run = [&](int threads) {
    std::vector<Histogram> out(clouds.size());
    omp_set_num_threads(threads);
#pragma omp parallel for schedule(dynamic, 1)
    for (int i = 0; i < static_cast<int>(clouds.size()); ++i) {
      out[static_cast<std::size_t>(i)] = ComputeEsf(clouds[static_cast<std::size_t>(i)].points).histogram;
    }
    return out;
  };
  const auto one = run(1);
  const auto two = run(2);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one, two);
  // Two std::threads at the same time on the same cloud.
  auto f1 = std::async(std::launch::async, [&] { return ComputeEsf(clouds[3].points).histogram; });
  auto f2 = std::async(std::launch::async, [&] { return ComputeEsf(clouds[3].points).histogram; });
  EXPECT_EQ(f1.get(), one[3]);
  EXPECT_EQ(f2.get(), one[3]);
}

TEST(Esf, DegenerateCloudsReturnAZeroInvalidHistogram) {
  const Histogram zero{};
  std::vector<std::vector<Eigen::Vector3f>> cases = {
      {},
      {{1, 2, 3}},
      {{0, 0, 0}, {1, 1, 1}},
      {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}},                        // collinear
      std::vector<Eigen::Vector3f>(1000, Eigen::Vector3f(5, 5, 5)),  // duplicates of one point
  };
  std::vector<Eigen::Vector3f> two_points, line;
  for (int i = 0; i < 1000; ++i) two_points.emplace_back(i % 2, 0, 0);
  for (int i = 0; i < 1000; ++i) line.emplace_back(0.01f * i, 0.02f * i, 3.0f);
  cases.push_back(two_points);
  cases.push_back(line);
  for (const auto& points : cases) {
    const EsfResult r = ComputeEsf(points);
    EXPECT_FALSE(r.valid) << points.size() << " points";
    EXPECT_EQ(r.histogram, zero);
    EXPECT_EQ(r.triplets, 0);
  }
}

TEST(Esf, ThreeDistinctPointsAmongDuplicatesAreSampledWithinTheBudget) {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 300; ++i) points.emplace_back(Eigen::Vector3f(i % 3 == 0, i % 3 == 1, 0));
  EsfOptions options;
  options.samples = 2000;
  const EsfResult r = ComputeEsf(points, options);
  EXPECT_TRUE(r.valid);
  EXPECT_GT(r.triplets, 0);
  EXPECT_LE(r.attempts, 20 * options.samples);
}

TEST(Esf, InvariantToTranslationRotationAndScale) {
  const PointCloud cloud = test::BoxSurface({2.0, 1.0, 0.5}, 2000, 5);
  const Eigen::Isometry3d moved = Eigen::Translation3d(300, 200, -10) *
                                  Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ());
  PointCloud scaled = cloud;
  for (auto& p : scaled.points) p *= 7.0f;
  const Histogram h = ComputeEsf(cloud.points).histogram;
  EXPECT_LT(L1(h, ComputeEsf(test::Transformed(cloud, moved).points).histogram), 0.15);
  EXPECT_LT(L1(h, ComputeEsf(scaled.points).histogram), 0.15);
}

// PCL's ESFEstimation is the reference: the same shape must give a close distribution (not the
// same bits: both sample randomly), and much closer than a different shape does.
TEST(Esf, CloseToPclReferenceAndSeparatesShapes) {
  const std::vector<std::pair<std::string, PointCloud>> shapes = {
      {"cylinder", test::Cylinder(0.15, 3.0, 1500, 11, 0.01)},
      {"sphere", test::Sphere(1.0, 1500, 12, Eigen::Vector3d::Zero(), 0.01)},
      {"plane", test::Plane(2.0, 1.5, 1500, 13, 0.01)},
      {"box", test::BoxSurface({1.5, 1.0, 0.8}, 1500, 14)},
  };
  std::vector<Histogram> ours, pcl;
  for (const auto& [name, cloud] : shapes) {
    ours.push_back(ComputeEsf(cloud.points).histogram);
    pcl.push_back(PclEsf(cloud));
  }
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const double same = L1(ours[i], pcl[i]);
    std::printf("%-8s L1(ours, pcl) = %.3f; vs pcl of other shapes:", shapes[i].first.c_str(), same);
    for (std::size_t j = 0; j < shapes.size(); ++j) {
      if (j != i) std::printf(" %s %.3f", shapes[j].first.c_str(), L1(ours[i], pcl[j]));
    }
    std::printf("\n");
    EXPECT_LT(same, 0.15) << shapes[i].first;
    for (std::size_t j = 0; j < shapes.size(); ++j) {
      if (j == i) continue;
      EXPECT_GT(L1(ours[i], pcl[j]), std::max(0.5, 5.0 * same))
          << shapes[i].first << " vs " << shapes[j].first;
    }
  }
}

}  // namespace
}  // namespace landmarker
