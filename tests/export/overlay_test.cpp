// Overlays: masks are tinted with the class colour, pixels outside stay untouched, and PNGs
// round-trip exactly.
#include "landmarker/export/overlay.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {

TEST(Overlay, MasksAreTintedAndTheRestIsKept) {
  RgbImage image(200, 120);
  std::fill(image.rgb.begin(), image.rgb.end(), 100);
  BinaryMask mask(10, 20);
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 10; ++x) mask.set(x, y);
  }
  OverlayInstance inst;
  inst.box = {150, 80, 10, 20};
  inst.mask = &mask;
  inst.class_index = 1;
  inst.landmark_id = 7;
  OverlayStyle style;
  style.mask_alpha = 0.5;
  DrawOverlay(image, {inst}, {"pole", "tree"}, {}, style);
  const auto colour = ClassColour(1);
  const std::uint8_t* inside = image.at(155, 95);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(inside[c], (100 + colour[static_cast<std::size_t>(c)]) / 2.0, 1.0);
  const std::uint8_t* outside = image.at(120, 110);
  EXPECT_EQ(outside[0], 100);
  EXPECT_EQ(outside[1], 100);
  const std::uint8_t* legend = image.at(2, 2);
  EXPECT_LT(legend[0], 100);  // the legend darkens its corner
}

TEST(Overlay, PointsAreColouredByDepth) {
  RgbImage image(50, 50);
  DrawOverlay(image, {}, {}, {{10, 40, 1.0f}, {40, 40, 49.0f}}, OverlayStyle{});
  const std::uint8_t* near = image.at(10, 40);
  const std::uint8_t* far = image.at(40, 40);
  EXPECT_GT(near[0], near[2]);  // red-ish
  EXPECT_GT(far[2], far[0]);    // blue-ish
}

TEST(Overlay, PngRoundTrips) {
  RgbImage image(31, 17);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>(i * 7);
  const auto path = test::ScratchDir() / "o.png";
  WritePng(path, image);
  const RgbImage back = ReadRgbImage(path);
  EXPECT_EQ(back.width, 31);
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(Overlay, UnreadableImageNamesTheFile) {
  try {
    ReadRgbImage("/nonexistent/x.png");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.png"), std::string::npos);
  }
}

}  // namespace
}  // namespace landmarker
