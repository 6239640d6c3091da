// EncodeRleOfCrop must give exactly EncodeRle of the full image holding the crop.
#include "landmarker/export/rle.h"

#include <gtest/gtest.h>

#include <random>

namespace landmarker {
namespace {

TEST(RleCrop, EqualsEncodingTheFullImage) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const int W = 1 + static_cast<int>(rng() % 30), H = 1 + static_cast<int>(rng() % 20);
    const int w = 1 + static_cast<int>(rng() % W), h = 1 + static_cast<int>(rng() % H);
    const int x0 = static_cast<int>(rng() % (W - w + 1)), y0 = static_cast<int>(rng() % (H - h + 1));
    BinaryMask crop(w, h), full(W, H);
    const double density = (rng() % 100) / 100.0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if ((rng() % 1000) / 1000.0 < density) {
          crop.set(x, y);
          full.set(x0 + x, y0 + y);
        }
      }
    }
    const Rle expected = EncodeRle(full);
    const Rle actual = EncodeRleOfCrop(crop, x0, y0, W, H);
    ASSERT_EQ(actual, expected) << "trial " << trial;
    EXPECT_EQ(RleToString(actual), RleToString(expected));
  }
}

TEST(RleCrop, EmptyAndFullCrops) {
  EXPECT_EQ(EncodeRleOfCrop(BinaryMask(2, 2), 1, 1, 4, 4).counts, (std::vector<std::uint32_t>{16}));
  BinaryMask all(4, 4);
  std::fill(all.pixels.begin(), all.pixels.end(), 1);
  EXPECT_EQ(EncodeRleOfCrop(all, 0, 0, 4, 4).counts, (std::vector<std::uint32_t>{0, 16}));
}

}  // namespace
}  // namespace landmarker
