#include "landmarker/projection/mask_eval.h"

#include "landmarker/core/error.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <map>

namespace landmarker {
namespace {

struct Truth {
  int id = 0;
  std::vector<std::size_t> pixels;  // row-major indices outside the ignore mask
  PixelBox box;
};

PixelBox BoxOfPixels(const std::vector<std::size_t>& pixels, int width) {
  if (pixels.empty()) return {};
  int x0 = width, y0 = 1 << 30, x1 = -1, y1 = -1;
  for (std::size_t p : pixels) {
    const int x = static_cast<int>(p % width), y = static_cast<int>(p / width);
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace

void MaskEvalTotals::Add(const MaskEvalTotals& o) {
  ours += o.ours;
  truth += o.truth;
  matched += o.matched;
  sum_mask_iou += o.sum_mask_iou;
  sum_box_iou += o.sum_box_iou;
  ours_unmatched += o.ours_unmatched;
  truth_large += o.truth_large;
  truth_large_found += o.truth_large_found;
}

double BoxIou(const PixelBox& a, const PixelBox& b) {
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(a.x + a.w, b.x + b.w), y1 = std::min(a.y + a.h, b.y + b.h);
  const double inter = static_cast<double>(std::max(0, x1 - x0)) * std::max(0, y1 - y0);
  const double uni = static_cast<double>(a.w) * a.h + static_cast<double>(b.w) * b.h - inter;
  return uni <= 0 ? 0.0 : inter / uni;
}

MaskEvalTotals EvaluateInstances(const std::vector<EvalInstance>& ours, const std::vector<std::uint16_t>& truth,
                                 int width, int height, const std::set<int>& only_ids,
                                 const std::vector<std::uint8_t>& ignore, const MaskEvalOptions& options,
                                 std::vector<MatchedPair>* pairs) {
  MaskEvalTotals t;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  const auto ignored = [&](std::size_t p) { return !ignore.empty() && ignore[p]; };
  std::map<int, Truth> by_id;
  for (std::size_t p = 0; p < n && p < truth.size(); ++p) {
    const int id = truth[p];
    if (id == 0 || ignored(p) || (!only_ids.empty() && !only_ids.count(id))) continue;
    Truth& tr = by_id[id];
    tr.id = id;
    tr.pixels.push_back(p);
  }
  std::vector<Truth> truths;
  for (auto& [id, tr] : by_id) {
    tr.box = BoxOfPixels(tr.pixels, width);
    truths.push_back(std::move(tr));
  }
  t.truth = static_cast<int>(truths.size());

  // Our pixels (outside the ignore mask) per instance.
  std::vector<std::vector<std::size_t>> mine(ours.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const EvalInstance& e = ours[i];
    for (int y = 0; y < e.mask.height; ++y) {
      for (int x = 0; x < e.mask.width; ++x) {
        if (!e.mask.at(x, y)) continue;
        const int ix = e.box.x + x, iy = e.box.y + y;
        if (ix < 0 || iy < 0 || ix >= width || iy >= height) continue;
        const std::size_t p = static_cast<std::size_t>(iy) * width + ix;
        if (!ignored(p)) mine[i].push_back(p);
      }
    }
  }
  const auto iou = [&](std::size_t i, std::size_t j) {
    std::size_t inter = 0;
    // Both pixel lists are ascending (row-major scans): merge them.
    const auto& sa = mine[i];
    const auto& b = truths[j].pixels;
    std::size_t u = 0, v = 0;
    while (u < sa.size() && v < b.size()) {
      if (sa[u] == b[v]) {
        ++inter;
        ++u;
        ++v;
      } else if (sa[u] < b[v]) {
        ++u;
      } else {
        ++v;
      }
    }
    const double uni = static_cast<double>(sa.size() + b.size() - inter);
    return uni > 0 ? static_cast<double>(inter) / uni : 0.0;
  };

  // Our instances that only cover ignored pixels are not scored.
  std::vector<std::size_t> scored;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    if (!mine[i].empty()) scored.push_back(i);
  }
  t.ours = static_cast<int>(scored.size());
  std::vector<int> match_of_truth(truths.size(), -1);
  std::vector<double> iou_of_truth(truths.size(), 0.0);
  std::vector<bool> matched_ours(ours.size(), false);
  if (options.match_by_id) {
    for (std::size_t i : scored) {
      for (std::size_t j = 0; j < truths.size(); ++j) {
        if (truths[j].id != ours[i].id || match_of_truth[j] >= 0) continue;
        match_of_truth[j] = static_cast<int>(i);
        iou_of_truth[j] = iou(i, j);
        matched_ours[i] = true;
      }
    }
  } else {
    struct Pair {
      double iou;
      std::size_t i, j;
    };
    std::vector<Pair> candidates;
    for (std::size_t i : scored) {
      for (std::size_t j = 0; j < truths.size(); ++j) {
        if (BoxIou(ours[i].box, truths[j].box) <= 0.0) continue;
        const double v = iou(i, j);
        if (v >= options.min_iou) candidates.push_back({v, i, j});
      }
    }
    std::sort(candidates.begin(), candidates.end(), [](const Pair& a, const Pair& b) {
      return a.iou > b.iou || (a.iou == b.iou && (a.i < b.i || (a.i == b.i && a.j < b.j)));
    });
    for (const Pair& p : candidates) {
      if (matched_ours[p.i] || match_of_truth[p.j] >= 0) continue;
      matched_ours[p.i] = true;
      match_of_truth[p.j] = static_cast<int>(p.i);
      iou_of_truth[p.j] = p.iou;
    }
  }
  for (std::size_t j = 0; j < truths.size(); ++j) {
    const bool large = static_cast<int>(truths[j].pixels.size()) >= options.large_px;
    if (large) ++t.truth_large;
    if (match_of_truth[j] < 0) continue;
    ++t.matched;
    const auto i = static_cast<std::size_t>(match_of_truth[j]);
    const PixelBox our_box = BoxOfPixels(mine[i], width);
    const double box_iou = BoxIou(our_box, truths[j].box);
    t.sum_mask_iou += iou_of_truth[j];
    t.sum_box_iou += box_iou;
    if (pairs) {
      pairs->push_back({ours[i].id, truths[j].id, static_cast<int>(truths[j].pixels.size()),
                        static_cast<int>(mine[i].size()), iou_of_truth[j], box_iou, our_box,
                        truths[j].box});
    }
    if (large) ++t.truth_large_found;
  }
  for (std::size_t i : scored) {
    if (!matched_ours[i]) ++t.ours_unmatched;
  }
  return t;
}

std::vector<std::uint16_t> ReadInstanceImage(const std::filesystem::path& path, int& width, int& height) {
  const cv::Mat m = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (m.empty()) throw InputError(path.string(), "cannot read the instance image");
  if (m.channels() != 1) throw InputError(path.string(), "an instance image must have one channel");
  cv::Mat ids;
  m.convertTo(ids, CV_16U);
  width = ids.cols;
  height = ids.rows;
  std::vector<std::uint16_t> out(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    const auto* row = ids.ptr<std::uint16_t>(y);
    std::copy(row, row + width, out.begin() + static_cast<std::ptrdiff_t>(y) * width);
  }
  return out;
}

}  // namespace landmarker
