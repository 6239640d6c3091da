#include "io/text_scan.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace landmarker::io_detail {

bool LineReader::Next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  const char* begin = text_.data() + pos_;
  const std::size_t left = text_.size() - pos_;
  const void* nl = std::memchr(begin, '\n', left);
  std::size_t len = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - begin) : left;
  pos_ += nl ? len + 1 : len;
  if (len > 0 && begin[len - 1] == '\r') --len;
  line = std::string_view(begin, len);
  ++line_number_;
  return true;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> SplitWhitespace(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && IsSpace(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !IsSpace(s[i])) ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

void SplitFields(std::string_view s, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n && IsSpace(s[i])) ++i;
  if (i == n) return;
  for (;;) {
    const std::size_t start = i;
    while (i < n && !IsSpace(s[i]) && s[i] != ',') ++i;
    out.push_back(s.substr(start, i - start));
    while (i < n && IsSpace(s[i])) ++i;
    if (i == n) return;
    if (s[i] == ',') {
      ++i;
      while (i < n && IsSpace(s[i])) ++i;
      if (i == n) {
        out.push_back(std::string_view());  // a trailing comma leaves an empty last field
        return;
      }
    }
  }
}

std::optional<double> ParseDouble(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return std::nullopt;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ptr != token.data() + token.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) {
    // Denormal or overflowing spellings: fall back to strtod's rounding (inf or tiny).
    std::string copy(token);
    return std::strtod(copy.c_str(), nullptr);
  }
  if (ec != std::errc()) return std::nullopt;
  return value;
}

std::optional<std::uint64_t> ParseUnsigned(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || ptr != token.data() + token.size() || token.empty()) return std::nullopt;
  return value;
}

namespace {

template <class T>
bool ParseIntegerInto(std::string_view token, std::uint8_t* out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  T value{};
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec == std::errc() && ptr == token.data() + token.size()) {
    std::memcpy(out, &value, sizeof(T));
    return true;
  }
  if (ec == std::errc::result_out_of_range) return false;
  // "12.0" or "1e3" in an integer field: accept when integral and in range.
  const auto d = ParseDouble(token);
  if (!d || !std::isfinite(*d) || std::floor(*d) != *d) return false;
  if (*d < static_cast<double>(std::numeric_limits<T>::lowest()) ||
      *d > static_cast<double>(std::numeric_limits<T>::max())) {
    return false;
  }
  value = static_cast<T>(*d);
  std::memcpy(out, &value, sizeof(T));
  return true;
}

template <class T>
bool ParseFloatInto(std::string_view token, std::uint8_t* out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  T value{};
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ptr != token.data() + token.size()) return false;
  if (ec == std::errc::result_out_of_range) {
    std::string copy(token);
    value = static_cast<T>(std::strtod(copy.c_str(), nullptr));
  } else if (ec != std::errc()) {
    return false;
  }
  std::memcpy(out, &value, sizeof(T));
  return true;
}

}  // namespace

bool ParseScalarInto(std::string_view token, Scalar type, std::uint8_t* out) {
  switch (type) {
    case Scalar::kI8:
      return ParseIntegerInto<std::int8_t>(token, out);
    case Scalar::kU8:
      return ParseIntegerInto<std::uint8_t>(token, out);
    case Scalar::kI16:
      return ParseIntegerInto<std::int16_t>(token, out);
    case Scalar::kU16:
      return ParseIntegerInto<std::uint16_t>(token, out);
    case Scalar::kI32:
      return ParseIntegerInto<std::int32_t>(token, out);
    case Scalar::kU32:
      return ParseIntegerInto<std::uint32_t>(token, out);
    case Scalar::kI64:
      return ParseIntegerInto<std::int64_t>(token, out);
    case Scalar::kU64:
      return ParseIntegerInto<std::uint64_t>(token, out);
    case Scalar::kF32:
      return ParseFloatInto<float>(token, out);
    case Scalar::kF64:
      return ParseFloatInto<double>(token, out);
  }
  return false;
}

bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto ca = static_cast<unsigned char>(a[i]);
    const auto cb = static_cast<unsigned char>(b[i]);
    if (std::tolower(ca) != std::tolower(cb)) return false;
  }
  return true;
}

}  // namespace landmarker::io_detail
