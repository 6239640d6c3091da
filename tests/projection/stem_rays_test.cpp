// The stem fit of BuildLandmarkScene along the LiDAR's rays: with the map's source channel and
// the scans' positions (ScanPositionsByIndex), a thin pole whose map holds range noise along
// the rays gets its true radius; without them the fit is thin.
#include "landmarker/projection/landmark_points.h"
#include "mini_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace landmarker {
namespace {

constexpr int kPole = 3;
constexpr double kRadius = 0.0675;
const Eigen::Vector3d kBase(12, 3, 0);

struct Drive {
  PointCloud map;
  std::vector<Eigen::Vector3d> positions;  ///< by scan index
};

// A lamp post passed at 3-12 m by six scans (two sweeps each), 2 cm of range noise per point.
Drive PassThePole() {
  test::MiniWorld w;
  w.AddGround();
  w.AddCylinder(kBase, kRadius, 4.0, kPole);
  Drive d;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector3d origin(2.0 * k, 0.3, 1.73);
    const double bearing = std::atan2(kBase.y() - origin.y(), kBase.x() - origin.x()) * 180.0 / M_PI;
    for (int sweep = 0; sweep < 2; ++sweep) {
      const std::size_t first = d.map.size();
      w.Scan(origin, bearing - 8 + 0.1 * sweep, bearing + 8, 0.2, -6, 12, 0.4, 40.0, d.map);
      for (std::size_t i = first; i < d.map.size(); ++i) {
        const Eigen::Vector3d p = d.map.points[i].cast<double>();
        d.map.points[i] = (p + noise(rng) * (p - origin).normalized()).cast<float>();
        d.map.source.push_back(static_cast<std::uint32_t>(k));
      }
    }
    d.positions.push_back(origin);
  }
  return d;
}

LandmarkSet OnePole() {
  Landmark pole;
  pole.id = kPole;
  pole.class_name = "pole";
  pole.base = kBase;
  pole.centroid = kBase + Eigen::Vector3d(0, 0, 2.0);
  pole.height = 4.0;
  pole.diameter = 2.0 * kRadius;
  LandmarkSet set;
  set.landmarks = {pole};
  return set;
}

double StemRadius(const Drive& d, const std::vector<Eigen::Vector3d>& by_index, bool along_rays = true) {
  ProjectionOptions o;
  o.landmark_points = "labels";
  o.stem_along_rays = along_rays;
  const MapIndex index = BuildMapIndex(d.map, o);
  const LandmarkScene scene = BuildLandmarkScene(OnePole(), d.map, index, nullptr, o, {}, by_index);
  const std::vector<StemSection>& stem = scene.clouds.at(0).stem;
  return stem.empty() ? 0.0 : stem.front().radius;
}

TEST(StemAlongRays, ThePolesRadiusComesFromTheRaysOfTheScansTheMapNames) {
  const Drive d = PassThePole();
  const double without = StemRadius(d, {});
  ASSERT_GT(without, 0.0) << "the control fits a stem";
  EXPECT_LT(without, 0.95 * kRadius) << "range noise makes the distance fit thin";
  EXPECT_NEAR(StemRadius(d, d.positions), kRadius, 0.003);
  EXPECT_EQ(StemRadius(d, d.positions, false), without) << "projection.stem_along_rays off";
}

TEST(StemAlongRays, AMapWithoutSourcesOrPositionsFitsAsBefore) {
  Drive d = PassThePole();
  const double without = StemRadius(d, {});
  // Scans without a pose (NaN) and scans the positions do not hold leave the rays unknown.
  const std::vector<Eigen::Vector3d> no_pose(6, Eigen::Vector3d::Constant(std::nan("")));
  EXPECT_EQ(StemRadius(d, no_pose), without) << "no scan with a pose";
  for (auto& s : d.map.source) s += 6;
  EXPECT_EQ(StemRadius(d, d.positions), without) << "scans 6-11 unknown";
  for (auto& s : d.map.source) s -= 6;
  d.map.source.resize(d.map.size() / 2);
  EXPECT_EQ(StemRadius(d, d.positions), without) << "a source channel for half the points";
  d.map.source.clear();
  EXPECT_EQ(StemRadius(d, d.positions), without) << "no source channel";
}

}  // namespace
}  // namespace landmarker
