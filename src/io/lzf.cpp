#include "landmarker/io/lzf.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace landmarker {
namespace {

constexpr std::size_t kMaxLiteralRun = 32;
constexpr std::size_t kMaxDistance = 8192;  // 13-bit distance - 1
constexpr std::size_t kMaxMatch = 264;      // 7 + 255 + 2
constexpr int kHashBits = 16;

inline std::uint32_t Hash3(const std::uint8_t* p) {
  const std::uint32_t v = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
  return (v * 2654435761u) >> (32 - kHashBits);
}

/// Greedy LZF: hash the next 3 bytes, try the last position with that hash, extend the match.
/// Output goes straight into a buffer of the worst-case size (literal runs cost 1 byte per 32).
template <class Index>
std::vector<std::uint8_t> Compress(const std::uint8_t* in, std::size_t n) {
  std::vector<std::uint8_t> out(n + n / 32 + 16);
  std::uint8_t* op = out.data();
  std::uint8_t* literal_ctrl = nullptr;
  std::size_t literals = 0;
  auto literal = [&](std::uint8_t byte) {
    if (literals == 0) literal_ctrl = op++;
    *op++ = byte;
    if (++literals == kMaxLiteralRun) {
      *literal_ctrl = static_cast<std::uint8_t>(kMaxLiteralRun - 1);
      literals = 0;
    }
  };
  auto close_literals = [&] {
    if (literals == 0) return;
    *literal_ctrl = static_cast<std::uint8_t>(literals - 1);
    literals = 0;
  };
  // table[h] = 1 + the last position whose 3 bytes hashed to h (0 = none).
  std::vector<Index> table(std::size_t{1} << kHashBits, 0);
  std::size_t i = 0;
  while (i + 2 < n) {
    const std::uint32_t h = Hash3(in + i);
    const std::size_t candidate = table[h];
    table[h] = static_cast<Index>(i + 1);
    if (candidate != 0) {
      const std::size_t ref = candidate - 1;
      const std::size_t distance = i - ref;
      if (distance <= kMaxDistance && in[ref] == in[i] && in[ref + 1] == in[i + 1] &&
          in[ref + 2] == in[i + 2]) {
        const std::size_t max_len = std::min(kMaxMatch, n - i);
        std::size_t len = 3;
        while (len < max_len && in[ref + len] == in[i + len]) ++len;
        close_literals();
        const std::size_t off = distance - 1;
        const std::size_t code = len - 2;
        if (code < 7) {
          *op++ = static_cast<std::uint8_t>((code << 5) | (off >> 8));
        } else {
          *op++ = static_cast<std::uint8_t>((7 << 5) | (off >> 8));
          *op++ = static_cast<std::uint8_t>(code - 7);
        }
        *op++ = static_cast<std::uint8_t>(off & 0xff);
        // Index the last two positions of the match, as liblzf does: cheap and keeps runs going.
        for (std::size_t j = i + len - 2; j < i + len; ++j) {
          if (j + 2 < n) table[Hash3(in + j)] = static_cast<Index>(j + 1);
        }
        i += len;
        continue;
      }
    }
    literal(in[i]);
    ++i;
  }
  for (; i < n; ++i) literal(in[i]);
  close_literals();
  out.resize(static_cast<std::size_t>(op - out.data()));
  return out;
}

}  // namespace

std::vector<std::uint8_t> LzfCompress(const std::uint8_t* data, std::size_t size) {
  if (size < std::numeric_limits<std::uint32_t>::max()) return Compress<std::uint32_t>(data, size);
  return Compress<std::size_t>(data, size);
}

std::optional<std::size_t> LzfDecompress(const std::uint8_t* in, std::size_t in_size,
                                         std::uint8_t* out, std::size_t out_size) {
  std::size_t ip = 0;
  std::size_t op = 0;
  while (ip < in_size) {
    const std::size_t ctrl = in[ip++];
    if (ctrl < 32) {
      const std::size_t len = ctrl + 1;
      if (len > in_size - ip || len > out_size - op) return std::nullopt;
      std::memcpy(out + op, in + ip, len);
      ip += len;
      op += len;
      continue;
    }
    std::size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip >= in_size) return std::nullopt;
      len += in[ip++];
    }
    if (ip >= in_size) return std::nullopt;
    const std::size_t distance = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
    len += 2;
    if (distance > op || len > out_size - op) return std::nullopt;
    const std::size_t ref = op - distance;
    if (distance >= len) {
      std::memcpy(out + op, out + ref, len);
    } else if (distance == 1) {
      std::memset(out + op, out[ref], len);
    } else {
      // Overlapping: the reference repeats the last `distance` bytes; copy them period by period.
      for (std::size_t k = 0; k < len; k += distance) {
        std::memcpy(out + op + k, out + ref + k, std::min(distance, len - k));
      }
    }
    op += len;
  }
  return op;
}

}  // namespace landmarker
