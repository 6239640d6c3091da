#include "landmarker/geo/ins_pose.h"
#include "landmarker/core/error.h"
#include "landmarker/geo/pose.h"
#include "landmarker/geo/pose_options.h"

#include <gtest/gtest.h>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>

namespace landmarker {
namespace {

constexpr GeoPoint kOrigin{49.015003823272, 8.4342971002335, 116.43032836914};

TEST(InsPose, EnuTranslationIsGeographicLibLocalCartesian) {
  const InsFix fix{{49.0162, 8.4371, 118.0}, 0.01, -0.02, 1.2};
  const GeographicLib::LocalCartesian frame(kOrigin.latitude, kOrigin.longitude, kOrigin.altitude);
  double x, y, z;
  frame.Forward(fix.position.latitude, fix.position.longitude, fix.position.altitude, x, y, z);
  const Eigen::Isometry3d pose = MapFromInsFix(kOrigin, fix, PoseConvention::kEnu);
  EXPECT_LT((pose.translation() - Eigen::Vector3d(x, y, z)).norm(), 1e-9);
}

TEST(InsPose, EnuRotationIncludesMeridianConvergence) {
  // A level fix 2 km east of the origin heading east: in the origin's tangent plane its heading
  // is turned counter-clockwise by the meridian convergence, about dlon * sin(lat).
  const GeoPoint east = GeodeticFromEnu(kOrigin, {2000.0, 0.0, 0.0});
  const InsFix fix{east, 0.0, 0.0, 0.0};
  const Eigen::Isometry3d pose = MapFromInsFix(kOrigin, fix, PoseConvention::kEnu);
  const Eigen::Vector3d heading = pose.linear() * Eigen::Vector3d::UnitX();
  const double convergence = (east.longitude - kOrigin.longitude) * M_PI / 180.0 *
                             std::sin(kOrigin.latitude * M_PI / 180.0);
  EXPECT_NEAR(std::atan2(heading.y(), heading.x()), convergence, 2e-6);
  EXPECT_GT(convergence, 1e-4);  // the effect is real at this distance
  // At the origin itself the rotation is exactly Rz Ry Rx.
  const InsFix here{kOrigin, 0.03, 0.01, -2.6};
  EXPECT_LT((MapFromInsFix(kOrigin, here, PoseConvention::kEnu).linear() -
             RotationFromRollPitchYaw(0.03, 0.01, -2.6))
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
}

TEST(InsPose, KittiMercatorIsThePykittiFormula) {
  const InsFix fix{
      {49.014997147797, 8.4342801643975, 116.43227386475}, 0.036453, 0.008009, -2.6110049803847};
  // pykitti: scale = cos(lat0); t = [scale*lon*pi*R/180, scale*R*ln(tan((90+lat)*pi/360)), alt]
  const double R = 6378137.0;
  const double scale = std::cos(kOrigin.latitude * M_PI / 180.0);
  auto mx = [&](double lon) { return scale * lon * M_PI * R / 180.0; };
  auto my = [&](double lat) { return scale * R * std::log(std::tan((90.0 + lat) * M_PI / 360.0)); };
  const Eigen::Vector3d t(mx(fix.position.longitude) - mx(kOrigin.longitude),
                          my(fix.position.latitude) - my(kOrigin.latitude),
                          fix.position.altitude - kOrigin.altitude);
  const Eigen::Isometry3d pose = MapFromInsFix(kOrigin, fix, PoseConvention::kKittiMercator);
  EXPECT_LT((pose.translation() - t).norm(), 1e-6);
  EXPECT_LT((pose.linear() - RotationFromRollPitchYaw(fix.roll, fix.pitch, fix.yaw))
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
}

TEST(InsPose, ConventionNames) {
  EXPECT_EQ(ParsePoseConvention("enu"), PoseConvention::kEnu);
  EXPECT_EQ(ParsePoseConvention("kitti_mercator"), PoseConvention::kKittiMercator);
  EXPECT_THROW(ParsePoseConvention("utm"), Error);
}

TEST(PoseOptions, ChecksTheOrigin) {
  PoseOptions options;
  EXPECT_TRUE(options.Check().empty());
  options.origin = {49.0, 8.4};
  EXPECT_FALSE(options.Check().empty());
  options.origin = {99.0, 8.4, 0.0};
  EXPECT_FALSE(options.Check().empty());
  options.origin = {49.0, 8.4, 110.0};
  EXPECT_TRUE(options.Check().empty());
  EXPECT_EQ(options.limits().max_gap_ns, 200'000'000);
}

}  // namespace
}  // namespace landmarker
