#pragma once
// COCO run-length encoding, bit-exact with pycocotools (cocoapi common/maskApi.c): runs over the
// column-major pixel order starting with a run of zeros, and the compressed "counts" string
// (per-run delta to the run two before from the fourth run on, 5-bit groups with a continuation bit, +48).

#include "landmarker/export/mask.h"

#include <cstdint>
#include <string>
#include <vector>

namespace landmarker {

struct Rle {
  int height = 0;
  int width = 0;
  std::vector<std::uint32_t> counts;  ///< alternating runs of 0s and 1s, column-major
  bool operator==(const Rle& o) const = default;
};

Rle EncodeRle(const BinaryMask& mask);
BinaryMask DecodeRle(const Rle& rle);
/// EncodeRle of a width x height image that is empty except for `crop` placed with its top-left
/// pixel at (x0, y0) (the crop must lie inside the image); cost grows with the crop's area and
/// the number of columns, not the image's area.
Rle EncodeRleOfCrop(const BinaryMask& crop, int x0, int y0, int width, int height);
/// The compressed counts string pycocotools writes ("counts" of a compressed RLE).
std::string RleToString(const Rle& rle);
/// Parses a compressed counts string; throws InputError(source, ...) if malformed or if the runs do
/// not add up to height*width.
Rle RleFromString(const std::string& counts, int height, int width, const std::string& source = "RLE");
std::int64_t RleArea(const Rle& rle);
PixelBox RleBox(const Rle& rle);

}  // namespace landmarker
