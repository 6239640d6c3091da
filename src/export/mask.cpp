#include "landmarker/export/mask.h"

#include <algorithm>

namespace landmarker {

std::int64_t BinaryMask::Area() const {
  return std::count_if(pixels.begin(), pixels.end(), [](std::uint8_t v) { return v != 0; });
}

PixelBox BinaryMask::Box() const {
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = pixels.data() + static_cast<std::size_t>(y) * width;
    for (int x = 0; x < width; ++x) {
      if (!row[x]) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return {};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace landmarker
