// Scoring against an instance image: id and IoU matching, ignore masks, recall of large ones.
#include "landmarker/projection/mask_eval.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {

EvalInstance Rect(int id, int x, int y, int w, int h) {
  EvalInstance e;
  e.id = id;
  e.box = {x, y, w, h};
  e.mask = BinaryMask(w, h);
  std::fill(e.mask.pixels.begin(), e.mask.pixels.end(), 1);
  return e;
}

std::vector<std::uint16_t> Truth(int W, int H, const std::vector<EvalInstance>& rects) {
  std::vector<std::uint16_t> t(static_cast<std::size_t>(W) * H, 0);
  for (const auto& r : rects) {
    for (int y = r.box.y; y < r.box.y + r.box.h; ++y) {
      for (int x = r.box.x; x < r.box.x + r.box.w; ++x) t[static_cast<std::size_t>(y) * W + x] = static_cast<std::uint16_t>(r.id);
    }
  }
  return t;
}

TEST(MaskEval, IdMatchingScoresIouAndUnmatched) {
  const auto truth = Truth(40, 30, {Rect(1, 0, 0, 10, 20), Rect(2, 20, 0, 10, 10)});
  // Ours: id 1 shifted by 5 rows (IoU 15/25), id 7 has no counterpart, id 2 missing.
  const auto t = EvaluateInstances({Rect(1, 0, 5, 10, 20), Rect(7, 30, 20, 5, 5)}, truth, 40, 30, {}, {});
  EXPECT_EQ(t.ours, 2);
  EXPECT_EQ(t.truth, 2);
  EXPECT_EQ(t.matched, 1);
  EXPECT_NEAR(t.mean_mask_iou(), 150.0 / 250.0, 1e-9);
  EXPECT_NEAR(t.mean_box_iou(), 150.0 / 250.0, 1e-9);
  EXPECT_EQ(t.ours_unmatched, 1);
  EXPECT_EQ(t.truth_large, 1);  // 200 px: id 1 only
  EXPECT_EQ(t.truth_large_found, 1);
}

TEST(MaskEval, MatchedPairsCarryBothBoxes) {
  const auto truth = Truth(40, 30, {Rect(1, 0, 0, 10, 20)});
  std::vector<MatchedPair> pairs;
  EvaluateInstances({Rect(1, 2, 5, 10, 20)}, truth, 40, 30, {}, {}, {}, &pairs);
  ASSERT_EQ(pairs.size(), 1u);
  // Ours is the truth moved by (2, 5) px: the pair reports both boxes as they are.
  EXPECT_EQ(pairs[0].our_box.x, 2);
  EXPECT_EQ(pairs[0].our_box.y, 5);
  EXPECT_EQ(pairs[0].our_box.w, 10);
  EXPECT_EQ(pairs[0].our_box.h, 20);
  EXPECT_EQ(pairs[0].truth_box.x, 0);
  EXPECT_EQ(pairs[0].truth_box.y, 0);
  EXPECT_EQ(pairs[0].truth_box.w, 10);
  EXPECT_EQ(pairs[0].truth_box.h, 20);
  EXPECT_NEAR(pairs[0].box_iou, 8.0 * 15.0 / (2 * 200.0 - 8.0 * 15.0), 1e-9);
}

TEST(MaskEval, IouMatchingIgnoresIds) {
  const auto truth = Truth(40, 30, {Rect(1, 0, 0, 10, 20)});
  MaskEvalOptions o;
  o.match_by_id = false;
  auto t = EvaluateInstances({Rect(9, 0, 2, 10, 20)}, truth, 40, 30, {}, {}, o);
  EXPECT_EQ(t.matched, 1);
  o.min_iou = 0.95;
  t = EvaluateInstances({Rect(9, 0, 2, 10, 20)}, truth, 40, 30, {}, {}, o);
  EXPECT_EQ(t.matched, 0);
  EXPECT_EQ(t.ours_unmatched, 1);
}

TEST(MaskEval, IgnoredPixelsCountForNeitherSide) {
  const auto truth = Truth(40, 30, {Rect(1, 0, 0, 10, 20)});
  std::vector<std::uint8_t> ignore(40 * 30, 0);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) ignore[static_cast<std::size_t>(y) * 40 + x] = 1;
  }
  // Ours covers only the lower half: a perfect match once the top half is ignored.
  const auto t = EvaluateInstances({Rect(1, 0, 10, 10, 10)}, truth, 40, 30, {}, ignore);
  EXPECT_DOUBLE_EQ(t.mean_mask_iou(), 1.0);
  EXPECT_EQ(t.truth_large, 0);  // 100 px left
}

TEST(MaskEval, OnlyIdsRestrictsTheTruth) {
  const auto truth = Truth(40, 30, {Rect(1, 0, 0, 10, 20), Rect(2, 20, 0, 15, 15)});
  const auto t = EvaluateInstances({Rect(1, 0, 0, 10, 20)}, truth, 40, 30, {1}, {});
  EXPECT_EQ(t.truth, 1);
  EXPECT_DOUBLE_EQ(t.recall_large(), 1.0);
}

}  // namespace
}  // namespace landmarker
