#pragma once
// Scoring instance masks against a ground-truth instance image (one landmark id per pixel,
// 0 = none, as the simulator writes them): pairs are matched by landmark id (labelling
// ground-truth landmarks, whose ids are the image's) or greedily by mask IoU (detected
// landmarks), and the figures of the projection targets are accumulated: mean mask and box IoU
// of matched pairs, our instances without a counterpart, and recall of large true instances.
// Pixels of an optional ignore mask count for neither side (e.g. parts of a landmark the map
// never observed).

#include "landmarker/export/mask.h"

#include <cstdint>
#include <filesystem>
#include <set>
#include <vector>

namespace landmarker {

/// One instance: its landmark id and its mask cropped to `box` (image coordinates).
struct EvalInstance {
  int id = 0;
  PixelBox box;
  BinaryMask mask;
};

struct MaskEvalOptions {
  bool match_by_id = true;   ///< pair by landmark id; false: greedy by IoU
  double min_iou = 0.5;      ///< IoU matching: a pair needs at least this mask IoU [-]
  int large_px = 200;        ///< true instances with at least this many pixels enter the recall
};

struct MaskEvalTotals {
  int ours = 0;                  ///< our instances
  int truth = 0;                 ///< true instances (with >= 1 pixel outside the ignore mask)
  int matched = 0;
  double sum_mask_iou = 0.0;     ///< over matched pairs
  double sum_box_iou = 0.0;
  int ours_unmatched = 0;        ///< our instances without a true counterpart
  int truth_large = 0;           ///< true instances with >= large_px pixels
  int truth_large_found = 0;     ///< ... that have a matched instance of ours

  void Add(const MaskEvalTotals& o);
  double mean_mask_iou() const { return matched ? sum_mask_iou / matched : 0.0; }
  double mean_box_iou() const { return matched ? sum_box_iou / matched : 0.0; }
  double unmatched_fraction() const { return ours ? static_cast<double>(ours_unmatched) / ours : 0.0; }
  double recall_large() const { return truth_large ? static_cast<double>(truth_large_found) / truth_large : 1.0; }
};

/// One matched pair (for breakdowns by size or distance).
struct MatchedPair {
  int id = 0;              ///< our instance's landmark id
  int truth_id = 0;
  int truth_pixels = 0;    ///< outside the ignore mask
  int our_pixels = 0;
  double mask_iou = 0.0;
  double box_iou = 0.0;
  PixelBox our_box, truth_box;  ///< the boxes box_iou compares (truth: outside the ignore mask)
};

/// Scores one image (matched pairs appended to `pairs` when given). `truth` is width*height row-major ids; `only_ids` (if not empty) restricts
/// the true instances considered (e.g. to the landmarks given to the labeller); `ignore` (if not
/// empty, width*height, nonzero = ignore) removes pixels from both sides.
MaskEvalTotals EvaluateInstances(const std::vector<EvalInstance>& ours, const std::vector<std::uint16_t>& truth,
                                 int width, int height, const std::set<int>& only_ids,
                                 const std::vector<std::uint8_t>& ignore, const MaskEvalOptions& options = {},
                                 std::vector<MatchedPair>* pairs = nullptr);

/// Reads a 16-bit (or 8-bit) single-channel instance PNG; throws InputError naming the file.
std::vector<std::uint16_t> ReadInstanceImage(const std::filesystem::path& path, int& width, int& height);

/// Box IoU of two pixel boxes.
double BoxIou(const PixelBox& a, const PixelBox& b);

}  // namespace landmarker
