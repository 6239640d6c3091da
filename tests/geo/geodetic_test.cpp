#include "landmarker/geo/geodetic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace landmarker {
namespace {

constexpr GeoPoint kKarlsruhe{49.011213, 8.422885, 112.8};

TEST(Geodetic, EnuRoundTrip) {
  const Eigen::Vector3d enu(123.4, -567.8, 9.1);
  const GeoPoint p = GeodeticFromEnu(kKarlsruhe, enu);
  EXPECT_LT((EnuFromGeodetic(kKarlsruhe, p) - enu).norm(), 1e-6);
}

TEST(Geodetic, EnuAxesPointEastAndNorth) {
  // One arc-second of latitude is ~30.9 m at 49 deg; east-west is shorter by cos(lat).
  GeoPoint north = kKarlsruhe;
  north.latitude += 1.0 / 3600.0;
  const Eigen::Vector3d n = EnuFromGeodetic(kKarlsruhe, north);
  EXPECT_NEAR(n.x(), 0.0, 1e-3);
  EXPECT_NEAR(n.y(), 30.90, 0.05);
  GeoPoint east = kKarlsruhe;
  east.longitude += 1.0 / 3600.0;
  const Eigen::Vector3d e = EnuFromGeodetic(kKarlsruhe, east);
  EXPECT_NEAR(e.x(), 30.90 * std::cos(49.011213 * M_PI / 180.0), 0.1);
  EXPECT_NEAR(e.y(), 0.0, 1e-3);
}

TEST(Geodetic, KittiMercatorMatchesDevkitFormula) {
  // Independent evaluation of the devkit's latlonToMercator with scale = cos(lat0).
  GeoPoint p{49.012, 8.424, 113.0};
  const double scale = std::cos(kKarlsruhe.latitude * M_PI / 180.0);
  const double er = 6378137.0;
  auto mx = [&](double lon) { return scale * lon * M_PI * er / 180.0; };
  auto my = [&](double lat) { return scale * er * std::log(std::tan((90.0 + lat) * M_PI / 360.0)); };
  const Eigen::Vector3d expected(mx(p.longitude) - mx(kKarlsruhe.longitude),
                                 my(p.latitude) - my(kKarlsruhe.latitude), 0.2);
  EXPECT_LT((KittiMercatorFromGeodetic(kKarlsruhe, p) - expected).norm(), 1e-6);
  EXPECT_LT((KittiMercatorFromGeodetic(kKarlsruhe, GeodeticFromKittiMercator(kKarlsruhe, expected)) -
             expected).norm(), 1e-6);
}

TEST(Geodetic, MercatorAndTangentPlaneDifferAsDocumented) {
  // DOMAIN.md: at 49 deg N the Mercator convention is about +1.08 m/km north, -1.91 m/km east.
  GeoPoint north = GeodeticFromEnu(kKarlsruhe, {0, 1000, 0});
  GeoPoint east = GeodeticFromEnu(kKarlsruhe, {1000, 0, 0});
  const Eigen::Vector3d mn = KittiMercatorFromGeodetic(kKarlsruhe, north);
  const Eigen::Vector3d me = KittiMercatorFromGeodetic(kKarlsruhe, east);
  EXPECT_NEAR(mn.y() - 1000.0, 1.08, 0.3);
  EXPECT_NEAR(me.x() - 1000.0, -1.91, 0.3);
}

}  // namespace
}  // namespace landmarker
