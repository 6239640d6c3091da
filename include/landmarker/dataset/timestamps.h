#pragma once
// Timestamps as int64 nanoseconds since the Unix epoch (or since the start of a sequence for
// KITTI odometry). Parsed by hand: KITTI's "YYYY-MM-DD HH:MM:SS.fffffffff" carries nanoseconds,
// which strptime-style parsers and doubles (~0.2 us steps at 1.3e9 s) would lose.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace landmarker {

enum class TimestampFormat {
  kAuto,         ///< date-time if the text has ':', seconds if it has '.' or 'e', else nanoseconds
  kDateTime,     ///< "YYYY-MM-DD HH:MM:SS[.f...]" (UTC, up to 9 fraction digits)
  kSeconds,      ///< "123.456789012" or "1.036781e-01"
  kNanoseconds,  ///< an integer
};

/// "YYYY-MM-DD HH:MM:SS[.f...]" (UTC) -> ns since the epoch; nothing when malformed.
std::optional<std::int64_t> ParseDateTimeNs(std::string_view text);
/// Decimal seconds -> ns: exact for plain decimals (up to 9 fraction digits), through a double
/// for the exponent form; nothing when malformed.
std::optional<std::int64_t> ParseSecondsNs(std::string_view text);
/// An integer number of nanoseconds; nothing when malformed.
std::optional<std::int64_t> ParseNanoseconds(std::string_view text);
/// Any of the above by `format`.
std::optional<std::int64_t> ParseTimestamp(std::string_view text, TimestampFormat format);

/// One timestamp per line; trailing blank lines are ignored. Throws InputError
/// "FILE: line N: not a timestamp: '...'" on a malformed line.
std::vector<std::int64_t> ReadTimestampFile(const std::filesystem::path& path,
                                            TimestampFormat format = TimestampFormat::kAuto);

/// "2011-09-26 13:02:25.967790592" (UTC) for logs and JSON.
std::string FormatTimestamp(std::int64_t ns);

}  // namespace landmarker
