#include "landmarker/core/edit_distance.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(EditDistance("", ""), 0u);
  EXPECT_EQ(EditDistance("", "abc"), 3u);
  EXPECT_EQ(EditDistance("abc", ""), 3u);
  EXPECT_EQ(EditDistance("threshold", "threshold"), 0u);
  EXPECT_EQ(EditDistance("treshold", "threshold"), 1u);    // one insertion
  EXPECT_EQ(EditDistance("thresholds", "threshold"), 1u);  // one deletion
  EXPECT_EQ(EditDistance("--mpa", "--map"), 2u);           // a swap is two substitutions
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);        // the textbook pair
}

TEST(EditDistance, IsSymmetric) {
  EXPECT_EQ(EditDistance("radius_small", "radius_large"),
            EditDistance("radius_large", "radius_small"));
  EXPECT_EQ(EditDistance("don", "done"), EditDistance("done", "don"));
}

}  // namespace
}  // namespace landmarker
