#include "landmarker/segmentation/label_instances.h"

#include "scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace landmarker {
namespace {

void Append(std::vector<Eigen::Vector3f>& points, std::vector<std::uint32_t>& labels,
            const std::vector<Eigen::Vector3f>& part, std::uint32_t label) {
  points.insert(points.end(), part.begin(), part.end());
  labels.insert(labels.end(), part.size(), label);
}

TEST(LabelInstances, PolesWithSignsAndTreesWithCrowns) {
  std::vector<Eigen::Vector3f> points, part;
  std::vector<std::uint32_t> labels;
  test::AddPlane(part, -10, 10, -10, 10, 0.0, 0.2, 0.0, 1);
  Append(points, labels, part, 40);  // road
  part.clear();
  test::AddCylinder(part, 3, 0, 0.08, 0.0, 4.0, 0.1, 8, 0.0, 2);
  Append(points, labels, part, 80 | (7u << 16));  // pole with an instance id in the high bits
  part.clear();
  test::AddWall(part, 3.1, -0.3, 0.3, 3.5, 4.1, 0.05, 0.0, 3);
  Append(points, labels, part, 81);  // its sign
  part.clear();
  test::AddWall(part, -6, 2, 2.6, 2.0, 2.6, 0.05, 0.0, 4);
  Append(points, labels, part, 81);  // a sign on a wall, no pole
  part.clear();
  test::AddCylinder(part, -3, 4, 0.15, 0.0, 2.5, 0.1, 10, 0.0, 5);
  Append(points, labels, part, 71);  // trunk
  part.clear();
  for (double z = 2.5; z <= 6.0; z += 0.25) test::AddCylinder(part, -3, 4, 1.8, z, z, 1, 24, 0.0, 6);
  Append(points, labels, part, 70);  // its crown

  const auto instances = InstancesFromLabels(points, labels, {});
  ASSERT_EQ(instances.size(), 2u);
  EXPECT_EQ(instances[0].class_name, "pole");
  EXPECT_NEAR(instances[0].position.x(), 3.0, 0.1);
  EXPECT_NEAR(instances[0].geometry.height, 4.1, 0.1);
  EXPECT_EQ(instances[1].class_name, "tree");
  EXPECT_NEAR(instances[1].position.x(), -3.0, 0.05);
  EXPECT_NEAR(instances[1].position.y(), 4.0, 0.05);
  EXPECT_NEAR(instances[1].geometry.height, 6.0, 0.1);

  LabelGroundTruthOptions options;
  options.attach_crowns = false;
  options.range = 4.0;  // only the pole at 3 m
  const auto near = InstancesFromLabels(points, labels, options);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].class_name, "pole");
}

TEST(LabelInstances, RealScanCoversThePrbonnPoles) {
  LANDMARKER_REQUIRE_DATA(scan, "semantickitti_seq07/velodyne/000000.bin");
  LANDMARKER_REQUIRE_DATA(label, "semantickitti_seq07/labels/000000.label");
  LANDMARKER_REQUIRE_DATA(prbonn, "semantickitti_seq07/poles_gt_prbonn.json");
  const auto points = test::ReadBinPoints(scan);
  const auto labels = test::ReadLabelWords(label);
  ASSERT_EQ(points.size(), labels.size());
  LabelGroundTruthOptions options;
  options.range = 25.0;
  const auto instances = InstancesFromLabels(points, labels, options);
  std::ifstream in(prbonn);
  const auto json = nlohmann::json::parse(in);
  int near = 0, covered = 0;
  for (const auto& l : json["landmarks"]) {
    const Eigen::Vector2d xy(l["centroid"][0].get<double>(), l["centroid"][1].get<double>());
    if (xy.norm() > 25.0) continue;
    ++near;
    for (const auto& i : instances) {
      if ((i.position.head<2>() - xy).norm() < 1.0) {
        ++covered;
        break;
      }
    }
  }
  // DOMAIN.md: of the 11 PRBonn poles within 25 m, 5 are on pole/sign points and 3 on trunks;
  // the other 3 are on nothing the scan saw.
  EXPECT_EQ(near, 11);
  EXPECT_GE(covered, 7);
  for (const auto& i : instances) EXPECT_LE(i.position.head<2>().norm(), 25.0);
}

}  // namespace
}  // namespace landmarker
