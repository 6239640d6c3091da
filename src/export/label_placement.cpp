#include "landmarker/export/label_placement.h"

#include <algorithm>

namespace landmarker {
namespace {

bool Overlap(const PixelBox& a, const PixelBox& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

}  // namespace

std::vector<PixelBox> PlaceLabels(const std::vector<LabelRequest>& requests, int image_width,
                                  int image_height, const std::vector<PixelBox>& blocked,
                                  int max_steps) {
  constexpr int kGap = 2;  // between a text and its box, and between stacked texts [px]
  std::vector<PixelBox> placed;
  placed.reserve(requests.size());
  for (const LabelRequest& r : requests) {
    const int w = std::max(1, r.text_width), h = std::max(1, r.text_height);
    const int x = std::clamp(r.box.x, 0, std::max(0, image_width - w));
    const int above = r.box.y - kGap - h, below = r.box.y + r.box.h + kGap;
    std::vector<int> tops;
    for (int k = 0; k <= max_steps; ++k) tops.push_back(above - k * (h + kGap));
    for (int k = 0; k <= max_steps; ++k) tops.push_back(below + k * (h + kGap));
    auto is_free = [&](const PixelBox& t) {
      if (t.y < 0 || t.y + t.h > image_height) return false;
      for (const PixelBox& p : placed) {
        if (Overlap(t, p)) return false;
      }
      for (const PixelBox& b : blocked) {
        if (Overlap(t, b)) return false;
      }
      return true;
    };
    PixelBox chosen{x, std::clamp(above, 0, std::max(0, image_height - h)), w, h};
    for (int top : tops) {
      const PixelBox t{x, top, w, h};
      if (is_free(t)) {
        chosen = t;
        break;
      }
    }
    placed.push_back(chosen);
  }
  return placed;
}

}  // namespace landmarker
