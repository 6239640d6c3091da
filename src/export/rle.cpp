#include "landmarker/export/rle.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <algorithm>

namespace landmarker {

Rle EncodeRle(const BinaryMask& mask) {
  Rle rle{mask.height, mask.width, {}};
  std::uint8_t current = 0;
  std::uint32_t run = 0;
  for (int x = 0; x < mask.width; ++x) {
    for (int y = 0; y < mask.height; ++y) {
      const std::uint8_t v = mask.at(x, y) ? 1 : 0;
      if (v != current) {
        rle.counts.push_back(run);
        run = 0;
        current = v;
      }
      ++run;
    }
  }
  rle.counts.push_back(run);
  return rle;
}

Rle EncodeRleOfCrop(const BinaryMask& crop, int x0, int y0, int width, int height) {
  Rle rle{height, width, {}};
  // Runs in column-major order: a pending run of `current` values, appended to as we walk.
  std::uint8_t current = 0;
  std::uint64_t run = 0;
  auto add = [&](std::uint8_t v, std::uint64_t n) {
    if (n == 0) return;
    if (v != current) {
      rle.counts.push_back(static_cast<std::uint32_t>(run));
      run = 0;
      current = v;
    }
    run += n;
  };
  const std::uint64_t h = static_cast<std::uint64_t>(height);
  add(0, static_cast<std::uint64_t>(x0) * h);  // empty columns left of the crop
  for (int x = 0; x < crop.width; ++x) {
    add(0, static_cast<std::uint64_t>(y0));
    for (int y = 0; y < crop.height; ++y) add(crop.at(x, y) ? 1 : 0, 1);
    add(0, h - static_cast<std::uint64_t>(y0 + crop.height));
  }
  add(0, static_cast<std::uint64_t>(width - x0 - crop.width) * h);
  rle.counts.push_back(static_cast<std::uint32_t>(run));
  return rle;
}

BinaryMask DecodeRle(const Rle& rle) {
  BinaryMask mask(rle.width, rle.height);
  std::size_t position = 0;  // column-major index
  const std::size_t total = static_cast<std::size_t>(rle.width) * rle.height;
  for (std::size_t i = 0; i < rle.counts.size(); ++i) {
    const std::size_t end = std::min(total, position + rle.counts[i]);
    if (i % 2 == 1) {
      for (std::size_t p = position; p < end; ++p) {
        mask.set(static_cast<int>(p / rle.height), static_cast<int>(p % rle.height));
      }
    }
    position = end;
  }
  return mask;
}

std::string RleToString(const Rle& rle) {
  std::string out;
  for (std::size_t i = 0; i < rle.counts.size(); ++i) {
    long long x = rle.counts[i];
    if (i > 2) x -= static_cast<long long>(rle.counts[i - 2]);
    bool more = true;
    while (more) {
      char c = static_cast<char>(x & 0x1f);
      x >>= 5;  // arithmetic shift keeps the sign, as the reference does
      more = (c & 0x10) ? x != -1 : x != 0;
      if (more) c |= 0x20;
      out.push_back(static_cast<char>(c + 48));
    }
  }
  return out;
}

Rle RleFromString(const std::string& counts, int height, int width, const std::string& source) {
  if (height < 0 || width < 0) throw InputError(source, "RLE size must not be negative");
  Rle rle{height, width, {}};
  std::size_t p = 0;
  const long long total = static_cast<long long>(height) * width;
  long long sum = 0;
  while (p < counts.size()) {
    long long x = 0;
    int k = 0;
    bool more = true;
    while (more) {
      if (p >= counts.size()) throw InputError(source, "RLE counts string ends inside a number");
      const int c = static_cast<unsigned char>(counts[p]) - 48;
      if (c < 0 || c > 63) throw InputError(source, fmt::format("RLE counts has a bad character at {}", p));
      // 12 groups are 60 bits, more than any run of a 2^31 x 2^31 image; a 13th would shift
      // the sign extension below by 65 bits (undefined behaviour).
      if (k >= 12) throw InputError(source, "RLE counts has a number that is too long");
      x |= static_cast<long long>(c & 0x1f) << (5 * k);
      more = (c & 0x20) != 0;
      ++p;
      ++k;
      if (!more && (c & 0x10)) x |= -1LL << (5 * k);
    }
    const std::size_t m = rle.counts.size();
    if (m > 2) x += static_cast<long long>(rle.counts[m - 2]);
    if (x < 0 || x > total) throw InputError(source, fmt::format("RLE run {} is out of range ({})", m, x));
    sum += x;
    if (sum > total) throw InputError(source, "RLE runs exceed height*width");
    rle.counts.push_back(static_cast<std::uint32_t>(x));
  }
  if (sum != total) {
    throw InputError(source, fmt::format("RLE runs add up to {}, expected height*width = {}", sum, total));
  }
  return rle;
}

std::int64_t RleArea(const Rle& rle) {
  std::int64_t area = 0;
  for (std::size_t i = 1; i < rle.counts.size(); i += 2) area += rle.counts[i];
  return area;
}

PixelBox RleBox(const Rle& rle) {
  if (rle.height == 0) return {};
  long long position = 0;
  int x0 = rle.width, x1 = -1, y0 = rle.height, y1 = -1;
  for (std::size_t i = 0; i < rle.counts.size(); ++i) {
    const long long start = position;
    position += rle.counts[i];
    if (i % 2 == 0 || rle.counts[i] == 0) continue;
    const long long end = position - 1;
    const int xs = static_cast<int>(start / rle.height), xe = static_cast<int>(end / rle.height);
    x0 = std::min(x0, xs);
    x1 = std::max(x1, xe);
    if (xs != xe) {  // the run wraps into the next column: it spans the full height there
      y0 = 0;
      y1 = rle.height - 1;
    } else {
      y0 = std::min(y0, static_cast<int>(start % rle.height));
      y1 = std::max(y1, static_cast<int>(end % rle.height));
    }
  }
  if (x1 < 0) return {};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace landmarker
