// Regression tests for inputs that once tripped a sanitizer in the COCO parsers (tests/fuzz/).

#include "landmarker/core/error.h"
#include "landmarker/export/coco.h"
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

TEST(FuzzRegression, CocoIntegerFieldsOutOfRangeAreInputErrors) {
  // An image_id of 1.3e94 (parsed by nlohmann as a float) was converted to int64 without a
  // range check (UBSan float-cast-overflow); 2.5 is no integer either.
  for (const std::string id : {"1.3e94", "2.5", "-1e300"}) {
    const std::string text =
        R"({"images": [{"id": 1, "file_name": "a.png", "width": 8, "height": 6}],
            "categories": [{"id": 1, "name": "pole"}],
            "annotations": [{"id": 1, "image_id": )" + id +
        R"(, "category_id": 1, "bbox": [0, 0, 1, 1], "area": 1, "iscrowd": 0,
            "segmentation": [[0, 0, 1, 0, 1, 1]]}]})";
    try {
      ParseCoco(text, "fuzz.json");
      ADD_FAILURE() << "accepted image_id " << id;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInput) << id;
      EXPECT_NE(std::string(e.what()).find("image_id"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace landmarker
