// Regression tests for inputs that once tripped a sanitizer in the COCO parsers (tests/fuzz/).

#include "landmarker/core/error.h"
#include "landmarker/export/rle.h"

#include <gtest/gtest.h>

#include <string>

namespace landmarker {
namespace {

TEST(FuzzRegression, RleNumberOfThirteenGroupsIsRefusedWithoutShiftOverflow) {
  // 12 groups with the continuation bit ('0' + 32 = 'P'), then a last group with the sign bit
  // ('0' + 16 = '@'): the sign extension was -1LL << 65, undefined (UBSan shift-exponent).
  const std::string counts = std::string(12, 'P') + "@";
  try {
    RleFromString(counts, 4, 4, "mask.json");
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_NE(std::string(e.what()).find("too long"), std::string::npos) << e.what();
  }
  // Valid numbers of up to 7 groups (any uint32 delta) still parse: a run of 16 pixels.
  EXPECT_EQ(RleFromString("0`0", 4, 4).counts, (std::vector<std::uint32_t>{0, 16}));
}

}  // namespace
}  // namespace landmarker
