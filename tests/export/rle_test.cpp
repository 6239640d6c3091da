#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/export/rle.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

namespace landmarker {
namespace {

BinaryMask FromColumnMajorBits(int h, int w, const std::string& bits) {
  BinaryMask m(w, h);
  for (int i = 0; i < h * w; ++i) {
    if (bits[static_cast<std::size_t>(i)] == '1') m.set(i / h, i % h);
  }
  return m;
}

TEST(Rle, HandMadeMasksGiveKnownStrings) {
  // Worked by hand from the published encoding: runs start with zeros, column-major.
  EXPECT_EQ(RleToString(EncodeRle(BinaryMask(3, 3))), "9");  // one run of 9 zeros
  BinaryMask corner(2, 2);
  corner.set(0, 0);  // column-major bits 1000 -> runs 0,1,3
  EXPECT_EQ(EncodeRle(corner).counts, (std::vector<std::uint32_t>{0, 1, 3}));
  EXPECT_EQ(RleToString(EncodeRle(corner)), "013");
  BinaryMask full(2, 1);
  full.set(0, 0);
  full.set(1, 0);  // runs 0,2
  EXPECT_EQ(RleToString(EncodeRle(full)), "02");
  // A long run needs two 5-bit groups: 40 zeros = 0b01000 + 0b00001 -> 'X' ('8'+0x20) then '1'.
  EXPECT_EQ(RleToString(EncodeRle(BinaryMask(40, 1))), "X1");
  // Deltas from the fourth run on: runs 5,2,5,2 -> "5", "2", "5", delta 0 -> "0".
  BinaryMask stripes(1, 14);
  for (int y : {5, 6, 12, 13}) stripes.set(0, y);
  EXPECT_EQ(EncodeRle(stripes).counts, (std::vector<std::uint32_t>{5, 2, 5, 2}));
  EXPECT_EQ(RleToString(EncodeRle(stripes)), "5250");
  // A negative delta: runs 1,10,1,2 -> 1, 10(':'), 1, 2-10=-8 -> 0b11000 -> 'H'.
  BinaryMask negative(1, 14);
  for (int y = 1; y <= 10; ++y) negative.set(0, y);
  for (int y = 12; y <= 13; ++y) negative.set(0, y);
  EXPECT_EQ(RleToString(EncodeRle(negative)), "1:1H");
}

TEST(Rle, DecodeInvertsEncode) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 40), h = 1 + static_cast<int>(rng() % 40);
    BinaryMask m(w, h);
    const double p = (rng() % 100) / 100.0;
    for (auto& v : m.pixels) v = (rng() % 1000) < p * 1000 ? 1 : 0;
    const Rle rle = EncodeRle(m);
    EXPECT_EQ(DecodeRle(rle), m);
    EXPECT_EQ(RleFromString(RleToString(rle), h, w), rle);
    EXPECT_EQ(RleArea(rle), m.Area());
    const PixelBox a = RleBox(rle), b = m.Box();
    EXPECT_EQ(std::tie(a.x, a.y, a.w, a.h), std::tie(b.x, b.y, b.w, b.h));
  }
}

TEST(Rle, ReferenceVectorsFromCocoApi) {
  LANDMARKER_REQUIRE_DATA(path, "coco_rle/reference_vectors.txt");
  std::ifstream in(path);
  int checked = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    int h = 0, w = 0;
    std::string counts, bits;
    fields >> h >> w >> counts >> bits;
    ASSERT_EQ(bits.size(), static_cast<std::size_t>(h * w)) << line;
    const BinaryMask mask = FromColumnMajorBits(h, w, bits);
    EXPECT_EQ(RleToString(EncodeRle(mask)), counts) << "h=" << h << " w=" << w;
    EXPECT_EQ(DecodeRle(RleFromString(counts, h, w)), mask);
    ++checked;
  }
  EXPECT_EQ(checked, 50);
}

TEST(Rle, MalformedStringsAreRejected) {
  EXPECT_THROW(RleFromString("X", 40, 1), Error);   // ends inside a number
  EXPECT_THROW(RleFromString("5", 3, 3), Error);    // runs add up to 5, not 9
  EXPECT_THROW(RleFromString("9 ", 3, 3), Error);   // bad character
  EXPECT_THROW(RleFromString(":", 3, 3), Error);    // 10 > 9 pixels
  EXPECT_THROW(RleFromString(std::string(20, 'o'), 3, 3), Error);  // number too long
}

}  // namespace
}  // namespace landmarker
