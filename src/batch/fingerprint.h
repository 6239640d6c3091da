#pragma once
// Small non-cryptographic hashing for change detection (config and input fingerprints).

#include <cstdint>
#include <string>
#include <string_view>

namespace landmarker {

inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ULL;
std::uint64_t Fnv1a(std::string_view text, std::uint64_t hash = kFnvOffset);
std::string HashHex(std::string_view text);

}  // namespace landmarker
