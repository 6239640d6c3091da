#pragma once
// LZF (the byte-oriented LZ77 variant PCD's binary_compressed uses), written from the format
// description: a control byte < 32 starts a run of ctrl+1 literal bytes; otherwise its top three
// bits are a length (7 = one more length byte follows) and the low five bits plus the next byte
// are a back-reference distance - 1 (at most 8192 back), copying length + 2 bytes.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace landmarker {

/// Compresses `size` bytes; the output is never more than size + size / 32 + 1 bytes.
std::vector<std::uint8_t> LzfCompress(const std::uint8_t* data, std::size_t size);

/// Decompresses into `out` (capacity `out_size`); returns the number of bytes produced, or
/// nullopt when the stream is corrupt (a reference before the start, a run past either end).
/// Never reads or writes out of bounds.
std::optional<std::size_t> LzfDecompress(const std::uint8_t* in, std::size_t in_size,
                                         std::uint8_t* out, std::size_t out_size);

}  // namespace landmarker
