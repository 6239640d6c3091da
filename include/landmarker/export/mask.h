#pragma once
// A binary instance mask over an image (row-major, one byte per pixel, 0 or 1) and its tight box.

#include <cstdint>
#include <vector>

namespace landmarker {

/// Axis-aligned pixel box in COCO form: [x, y, w, h], top-left origin; w = h = 0 when empty.
struct PixelBox {
  int x = 0;
  int y = 0;
  int w = 0;
  int h = 0;
  bool empty() const { return w <= 0 || h <= 0; }
};

struct BinaryMask {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< row-major, size width*height, values 0/1

  BinaryMask() = default;
  BinaryMask(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, 0) {}

  std::uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  void set(int x, int y, std::uint8_t v = 1) { pixels[static_cast<std::size_t>(y) * width + x] = v; }
  /// Number of set pixels.
  std::int64_t Area() const;
  /// Tight box of the set pixels.
  PixelBox Box() const;
  bool operator==(const BinaryMask& o) const = default;
};

}  // namespace landmarker
