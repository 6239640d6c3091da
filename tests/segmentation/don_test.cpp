#include "landmarker/segmentation/don.h"

#include "pcl_reference.h"
#include "scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace landmarker {
namespace {

double Agreement(const std::vector<float>& a, const std::vector<float>& b) {
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += std::abs(a[i] - b[i]) < 0.05f;
  return static_cast<double>(same) / static_cast<double>(a.size());
}

TEST(Don, MagnitudeOfUnitNormals) {
  const Eigen::Vector3f up(0, 0, 1), side(1, 0, 0);
  EXPECT_FLOAT_EQ(DonMagnitude(up, up, false), 0.0f);
  EXPECT_NEAR(DonMagnitude(up, side, false), std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(DonMagnitude(up, -up, false), 1.0f, 1e-6f);
  EXPECT_NEAR(DonMagnitude(up, -up, true), 0.0f, 1e-6f);  // flipped to the small one's side
  EXPECT_FLOAT_EQ(DonMagnitude(up, Eigen::Vector3f::Constant(NAN), true), 0.0f);
}

TEST(Don, RemovesGroundAndWallKeepsPole) {
  std::vector<Eigen::Vector3f> points;
  test::AddPlane(points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);
  const std::size_t ground_end = points.size();
  test::AddWall(points, 4.0, -8, 8, 0.0, 4.0, 0.08, 0.01, 2);
  const std::size_t wall_end = points.size();
  test::AddCylinder(points, -2, 1, 0.1, 0.1, 5.0, 0.05, 16, 0.003, 3);
  const DonResult don = ComputeDon(points, {});
  // Kept share per 0.5 m height band of the wall and the pole; ground away from the wall foot.
  std::vector<int> wall_kept(10, 0), wall_all(10, 0), pole_kept(10, 0), pole_all(10, 0);
  std::size_t open_ground = 0, open_ground_kept = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool kept = don.magnitude[i] > 0.25f;
    const int band = std::min(9, static_cast<int>(points[i].z() * 2.0f));
    if (i < ground_end) {
      const bool near_objects = points[i].x() > 1.0f || (points[i].head<2>() - Eigen::Vector2f(-2, 1)).norm() < 0.5f;
      if (!near_objects) {
        ++open_ground;
        open_ground_kept += kept;
      }
    } else if (i < wall_end) {
      ++wall_all[static_cast<std::size_t>(band)];
      wall_kept[static_cast<std::size_t>(band)] += kept;
    } else {
      ++pole_all[static_cast<std::size_t>(band)];
      pole_kept[static_cast<std::size_t>(band)] += kept;
    }
  }
  EXPECT_LT(open_ground_kept, open_ground / 100);
  for (std::size_t band = 0; band < 10; ++band) {
    // Above 1 m the wall is flat at both scales; lower, the 2 m sphere sees the ground too.
    if (band >= 2 && wall_all[band] > 0) {
      EXPECT_LT(wall_kept[band], wall_all[band] / 50) << band;
    }
    // Above 2 m the pole is a line at the large scale, whose normal is any horizontal direction:
    // about 2/3 of the points pass (as with PCL), enough to keep the pole connected.
    if (pole_all[band] > 0) {
      EXPECT_GT(pole_kept[band], pole_all[band] / 2) << band;
    }
  }
}

/// The side of a thin vertical pole a drive past sees: an arc of +-70 deg facing +x.
void AddPoleSeenFromOneSide(std::vector<Eigen::Vector3f>& out, double cx, double cy, double radius,
                            double z0, double z1) {
  for (double z = z0; z <= z1 + 1e-9; z += 0.04) {
    for (int k = -6; k <= 6; ++k) {
      const double a = k * (70.0 / 6.0) * M_PI / 180.0;
      out.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a), z);
    }
  }
}

/// Share of points[begin, end) with z in [z0, z1] that `don` kept.
double KeptShare(const std::vector<Eigen::Vector3f>& points, const DonResult& don,
                 std::size_t begin, std::size_t end, float z0, float z1 = 1e9f) {
  std::vector<bool> kept(points.size(), false);
  for (auto i : don.kept) kept[i] = true;
  std::size_t all = 0, in = 0;
  for (std::size_t i = begin; i < end; ++i) {
    if (points[i].z() < z0 || points[i].z() > z1) continue;
    ++all;
    in += kept[i];
  }
  return static_cast<double>(in) / static_cast<double>(std::max<std::size_t>(all, 1));
}

// A thin pole seen from one side has the same normal at both radii above the ground (|DoN| near
// 0), so |DoN| alone drops its upper part; the vertical-line rule keeps it, and keeps neither a
// horizontal wire nor the ground.
TEST(Don, KeepsFreeStandingThinPoleByItsVerticalLine) {
  std::vector<Eigen::Vector3f> points;
  test::AddPlane(points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);
  const std::size_t ground_end = points.size();
  AddPoleSeenFromOneSide(points, 0.0, 0.0, 0.04, 0.05, 6.0);
  const std::size_t pole_end = points.size();
  for (double y = -6; y <= 6; y += 0.04) points.emplace_back(3.0f, static_cast<float>(y), 6.0f);
  auto kept_share = [&](const DonResult& don, std::size_t begin, std::size_t end, float min_z) {
    return KeptShare(points, don, begin, end, min_z);
  };
  DonOptions by_don_only;
  by_don_only.line_linearity = 1.0;
  by_don_only.small_line_linearity = 1.0;
  const DonResult plain = ComputeDon(points, by_don_only);
  EXPECT_LT(kept_share(plain, ground_end, pole_end, 2.5f), 0.3);
  EXPECT_EQ(plain.kept_as_line, 0u);

  const DonResult with_lines = ComputeDon(points, {});
  EXPECT_EQ(with_lines.magnitude, plain.magnitude);  // the rule changes what is kept, not |DoN|
  EXPECT_GT(kept_share(with_lines, ground_end, pole_end, 2.5f), 0.95);
  EXPECT_GT(with_lines.kept_as_line, 0u);
  // The wire is a line too, but horizontal; the ground is a plane.
  EXPECT_NEAR(kept_share(with_lines, pole_end, points.size(), 0.0f),
              kept_share(plain, pole_end, points.size(), 0.0f), 1e-9);
  EXPECT_NEAR(kept_share(with_lines, 0, ground_end, -1.0f), kept_share(plain, 0, ground_end, -1.0f),
              1e-9);
}

// A thin post under a sign board (seed 11's missed sign post): the board fills the post's large
// neighbourhood with a vertical plane facing the same way as the post's side, so both normals
// agree and |DoN| drops the post, and the board makes that neighbourhood no line. Its small
// neighbourhood still is one: small_line_linearity keeps it, and neither the board nor the
// ground.
TEST(Don, KeepsAThinPostUnderASignBoardByItsSmallVerticalLine) {
  std::vector<Eigen::Vector3f> points;
  test::AddPlane(points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);
  const std::size_t ground_end = points.size();
  AddPoleSeenFromOneSide(points, 0.0, 0.0, 0.03, 0.05, 2.0);
  const std::size_t post_end = points.size();
  for (double y = -0.6; y <= 0.6; y += 0.03) {
    for (double z = 2.0; z <= 2.8; z += 0.03) points.emplace_back(0.05f, static_cast<float>(y), static_cast<float>(z));
  }
  auto kept_share = [&](const DonResult& don, std::size_t begin, std::size_t end, float z0, float z1) {
    return KeptShare(points, don, begin, end, z0, z1);
  };
  DonOptions off;
  off.small_line_linearity = 1.0;
  const DonResult before = ComputeDon(points, off);
  DonOptions on;
  on.small_line_linearity = 0.95;
  const DonResult with_small_lines = ComputeDon(points, on);
  std::printf("post 0.5-1.8 m kept: %.2f without, %.2f with the small-line rule\n",
              kept_share(before, ground_end, post_end, 0.5f, 1.8f),
              kept_share(with_small_lines, ground_end, post_end, 0.5f, 1.8f));
  EXPECT_LT(kept_share(before, ground_end, post_end, 0.5f, 1.8f), 0.5);
  EXPECT_GT(kept_share(with_small_lines, ground_end, post_end, 0.5f, 1.8f), 0.95);
  EXPECT_EQ(with_small_lines.magnitude, before.magnitude);
  EXPECT_NEAR(kept_share(with_small_lines, post_end, points.size(), 0.0f, 9.0f),
              kept_share(before, post_end, points.size(), 0.0f, 9.0f), 1e-9);
  EXPECT_NEAR(kept_share(with_small_lines, 0, ground_end, -1.0f, 9.0f),
              kept_share(before, 0, ground_end, -1.0f, 9.0f), 1e-9);
}

TEST(Don, MatchesPclOnARealScan) {
  LANDMARKER_REQUIRE_DATA(scan, "semantickitti_seq07/velodyne/000000.bin");
  const auto points = test::Crop(test::ReadBinPoints(scan), 0, 12, -6, 6);
  ASSERT_GT(points.size(), 5000u);
  DonOptions options;
  options.orientation = "viewpoint";
  const auto pcl = test::PclDon(points, options.radius_small, options.radius_large, Eigen::Vector3f::Zero());
  options.approximate_large = false;
  const double exact = Agreement(ComputeDon(points, options).magnitude, pcl);
  options.approximate_large = true;
  const double approximate = Agreement(ComputeDon(points, options).magnitude, pcl);
  std::printf("DoN agreement with PCL on %zu points: exact %.4f, approximate %.4f\n", points.size(),
              exact, approximate);
  EXPECT_GE(exact, 0.98);
  EXPECT_GE(approximate, 0.95);
}

}  // namespace
}  // namespace landmarker
