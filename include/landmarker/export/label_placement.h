#pragma once
// Where the "class #id distance" texts of an overlay go so that they do not cover each other:
// far landmarks crowd the middle of a street image, and texts drawn at one fixed place over
// each box ran into one another.

#include "landmarker/export/mask.h"

#include <vector>

namespace landmarker {

/// One text to place: the box it belongs to and the text's own size [px].
struct LabelRequest {
  PixelBox box;
  int text_width = 0;
  int text_height = 0;
};

/// The text rectangle of each request (same order). Requests are placed in the given order,
/// each at the first free spot of: just above its box, then up to `max_steps` lines higher,
/// then just below its box and up to `max_steps` lines lower; free = inside the image and
/// overlapping neither an earlier text nor a `blocked` area (the legend). A text with no free
/// spot goes just above its box (clamped into the image). Deterministic.
std::vector<PixelBox> PlaceLabels(const std::vector<LabelRequest>& requests, int image_width,
                                  int image_height, const std::vector<PixelBox>& blocked,
                                  int max_steps = 4);

}  // namespace landmarker
