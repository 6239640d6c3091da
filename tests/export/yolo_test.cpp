// YOLO segmentation lines: normalisation, and joined multi-part instances that still rasterise
// (even-odd, pycocotools' rule) to exactly the original mask.
#include "landmarker/export/yolo.h"
#include "pycoco_raster.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

namespace landmarker {
namespace {

TEST(Yolo, LineIsNormalisedPolygon) {
  const Polygons square = {{2, 1, 6, 1, 6, 3, 2, 3}};
  EXPECT_EQ(YoloSegmentLine(1, square, 8, 4),
            "1 0.250000 0.250000 0.750000 0.250000 0.750000 0.750000 0.250000 0.750000");
}

TEST(Yolo, JoinedPiecesRasteriseToTheSameMask) {
  // Three pieces (one with a hole) of one instance.
  BinaryMask m(30, 20);
  for (int y = 2; y < 8; ++y) {
    for (int x = 2; x < 9; ++x) m.set(x, y);
  }
  for (int y = 10; y < 18; ++y) {
    for (int x = 15; x < 27; ++x) {
      if (!(x >= 19 && x < 22 && y >= 12 && y < 15)) m.set(x, y);
    }
  }
  m.set(12, 5);
  const Polygons polygons = MaskToPolygons(m);
  ASSERT_EQ(polygons.size(), 3u);
  const std::vector<double> joined = JoinPolygons(polygons);
  EXPECT_EQ(test::PycocoRasterize(joined, m.height, m.width), m);
}

TEST(Yolo, DataYamlListsClassesByZeroBasedId) {
  const std::string yaml = YoloDataYaml("/data/run", {"images/image_02"}, {"pole", "tree"});
  EXPECT_THAT(yaml, ::testing::HasSubstr("path: \"/data/run\""));
  EXPECT_THAT(yaml, ::testing::HasSubstr("  0: \"pole\"\n  1: \"tree\"\n"));
  EXPECT_THAT(yaml, ::testing::HasSubstr("train:\n  - \"images/image_02\""));
}

}  // namespace
}  // namespace landmarker
