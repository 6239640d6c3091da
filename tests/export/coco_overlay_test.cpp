#include "landmarker/export/coco_overlay.h"
#include "landmarker/export/overlay.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {

namespace fs = std::filesystem;

// A grey 200x100 image with one 20x30 square annotated at (150, 50).
struct Fixture {
  fs::path dir;
  CocoDataset coco;
};

Fixture Make(MaskFormat format) {
  Fixture f;
  f.dir = test::ScratchDir();
  RgbImage grey(200, 100);
  std::fill(grey.rgb.begin(), grey.rgb.end(), std::uint8_t{128});
  WritePng(f.dir / "images" / "cam" / "0001.png", grey);
  f.coco.image_root = (f.dir / "images").string();
  f.coco.categories = {{1, "pole", "landmark"}, {2, "tree", "landmark"}};
  CocoImage image;
  image.id = 7;
  image.file_name = "cam/0001.png";
  image.width = 200;
  image.height = 100;
  f.coco.images.push_back(image);
  BinaryMask mask(200, 100);
  for (int y = 50; y < 80; ++y) {
    for (int x = 150; x < 170; ++x) mask.set(x, y);
  }
  CocoAnnotation a;
  a.id = 1;
  a.image_id = 7;
  a.category_id = 2;
  a.landmark_id = 42;
  SetAnnotationMask(a, mask, format);
  f.coco.annotations.push_back(a);
  return f;
}

TEST(CocoOverlay, TintsTheMaskAndLeavesTheRestOfTheImage) {
  for (MaskFormat format : {MaskFormat::kPolygon, MaskFormat::kRle}) {
    Fixture f = Make(format);
    const auto result = WriteCocoOverlays(f.coco, f.dir / "out");
    EXPECT_EQ(result.written, 1);
    EXPECT_TRUE(result.missing_images.empty());
    const RgbImage overlay = ReadRgbImage(f.dir / "out" / "cam_0001.png");
    ASSERT_EQ(overlay.width, 200);
    const std::uint8_t* inside = overlay.at(160, 70);
    const std::uint8_t* outside = overlay.at(40, 85);  // away from mask, box, its text and legend
    EXPECT_TRUE(inside[0] != 128 || inside[1] != 128 || inside[2] != 128);
    // The tree colour dominates inside the mask.
    EXPECT_EQ(ClassColour(1)[1] > ClassColour(1)[0], inside[1] > inside[0]);
    EXPECT_EQ(outside[0], 128);
    EXPECT_EQ(outside[1], 128);
    EXPECT_EQ(outside[2], 128);
  }
}

TEST(CocoOverlay, MissingOrWrongSizeImagesAreListedAndSkipped) {
  Fixture f = Make(MaskFormat::kRle);
  CocoImage missing = f.coco.images[0];
  missing.id = 8;
  missing.file_name = "cam/0002.png";
  f.coco.images.push_back(missing);
  CocoImage wrong_size = f.coco.images[0];
  wrong_size.id = 9;
  wrong_size.width = 300;
  f.coco.images.push_back(wrong_size);
  const auto result = WriteCocoOverlays(f.coco, f.dir / "out");
  EXPECT_EQ(result.written, 1);
  EXPECT_EQ(result.missing_images, (std::vector<std::string>{"cam/0002.png", "cam/0001.png"}));
}

TEST(CocoOverlay, FilterAndLimitSelectImages) {
  Fixture f = Make(MaskFormat::kPolygon);
  CocoOverlayOptions options;
  options.filter = "other_camera";
  EXPECT_EQ(WriteCocoOverlays(f.coco, f.dir / "out", options).written, 0);
  options.filter = "cam/";
  options.max_images = 1;
  EXPECT_EQ(WriteCocoOverlays(f.coco, f.dir / "out", options).written, 1);
}

}  // namespace
}  // namespace landmarker
