#pragma once
// Small text helpers for the headers and ASCII bodies of cloud files: line iteration with line
// numbers over an in-memory buffer, whitespace splitting, and number parsing with
// std::from_chars (no locale, no allocation). Everything is bounded by the buffer's size.

#include "io/columns.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace landmarker::io_detail {

/// Walks a buffer line by line ("\n" or "\r\n"); line numbers start at 1.
class LineReader {
 public:
  explicit LineReader(std::string_view text, std::size_t first_line = 1)
      : text_(text), line_number_(first_line - 1) {}
  /// The next line without its terminator; false at the end of the buffer.
  bool Next(std::string_view& line);
  std::size_t line_number() const { return line_number_; }
  /// Offset just past the last line returned (its terminator included).
  std::size_t offset() const { return pos_; }
  bool at_end() const { return pos_ >= text_.size(); }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_number_;
};

inline bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

std::string_view Trim(std::string_view s);
std::vector<std::string_view> SplitWhitespace(std::string_view s);
/// Splits at whitespace and commas (several separators in a row count as one, except that two
/// commas with only whitespace between them leave an empty field, reported as an empty token).
void SplitFields(std::string_view s, std::vector<std::string_view>& out);

/// A whole token as a double ("nan", "inf", a leading '+' accepted); nullopt otherwise.
std::optional<double> ParseDouble(std::string_view token);
/// A whole token as a non-negative integer; nullopt otherwise.
std::optional<std::uint64_t> ParseUnsigned(std::string_view token);

/// Parses `token` as a value of type `type` and stores its native (little-endian) bytes at
/// `out`. Integer fields also accept an integral float spelling ("12.0"). False when the token
/// is not a number or out of the type's range.
bool ParseScalarInto(std::string_view token, Scalar type, std::uint8_t* out);

/// Case-insensitive ASCII equality.
bool EqualsIgnoreCase(std::string_view a, std::string_view b);

}  // namespace landmarker::io_detail
