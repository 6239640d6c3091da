#include "landmarker/dataset/timestamps.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace landmarker {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Reads exactly `digits` decimal digits at s[pos].
bool Digits(std::string_view s, std::size_t pos, std::size_t digits, int& out) {
  if (pos + digits > s.size()) return false;
  out = 0;
  for (std::size_t i = pos; i < pos + digits; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    out = out * 10 + (s[i] - '0');
  }
  return true;
}

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
std::int64_t DaysFromCivil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

// Nanoseconds from a fraction of up to 9 digits (more digits are truncated).
bool Fraction(std::string_view s, std::int64_t& ns) {
  if (s.empty()) return false;
  ns = 0;
  std::size_t used = 0;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    if (used < 9) ns = ns * 10 + (c - '0'), ++used;
  }
  for (; used < 9; ++used) ns *= 10;
  return true;
}

// Whole seconds whose nanoseconds (plus a fraction) fit in int64: about 1677..2262.
constexpr std::int64_t kMaxSeconds = std::numeric_limits<std::int64_t>::max() / 1'000'000'000 - 1;

}  // namespace

std::optional<std::int64_t> ParseDateTimeNs(std::string_view text) {
  const std::string_view s = Trim(text);
  int year, month, day, hour, minute, second;
  if (s.size() < 19 || s[4] != '-' || s[7] != '-' || (s[10] != ' ' && s[10] != 'T') ||
      s[13] != ':' || s[16] != ':') {
    return std::nullopt;
  }
  if (!Digits(s, 0, 4, year) || !Digits(s, 5, 2, month) || !Digits(s, 8, 2, day) ||
      !Digits(s, 11, 2, hour) || !Digits(s, 14, 2, minute) || !Digits(s, 17, 2, second)) {
    return std::nullopt;
  }
  if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second > 60) {
    return std::nullopt;
  }
  std::int64_t fraction = 0;
  if (s.size() > 19) {
    if (s[19] != '.' || !Fraction(s.substr(20), fraction)) return std::nullopt;
  }
  const std::int64_t days =
      DaysFromCivil(year, static_cast<unsigned>(month), static_cast<unsigned>(day));
  const std::int64_t seconds = days * 86400 + hour * 3600 + minute * 60 + second;
  if (seconds > kMaxSeconds || seconds < -kMaxSeconds) return std::nullopt;  // int64 ns overflow
  return seconds * 1'000'000'000 + fraction;
}

std::optional<std::int64_t> ParseSecondsNs(std::string_view text) {
  std::string_view s = Trim(text);
  if (s.empty()) return std::nullopt;
  if (s.find_first_of("eE") != std::string_view::npos) {
    const std::string copy(s);
    char* end = nullptr;
    const double x = std::strtod(copy.c_str(), &end);
    if (end != copy.c_str() + copy.size() || !std::isfinite(x) || std::abs(x) > 9.2e9) {
      return std::nullopt;
    }
    return static_cast<std::int64_t>(std::llround(x * 1e9));
  }
  bool negative = false;
  if (s.front() == '-' || s.front() == '+') {
    negative = s.front() == '-';
    s.remove_prefix(1);
  }
  const std::size_t dot = s.find('.');
  const std::string_view whole = s.substr(0, dot);
  if (whole.empty() && (dot == std::string_view::npos || dot + 1 >= s.size())) return std::nullopt;
  if (whole.size() > 10) return std::nullopt;  // > 300 years: not a timestamp in seconds
  std::int64_t seconds = 0;
  for (char c : whole) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
    seconds = seconds * 10 + (c - '0');
  }
  std::int64_t fraction = 0;
  if (dot != std::string_view::npos && dot + 1 < s.size() &&
      !Fraction(s.substr(dot + 1), fraction)) {
    return std::nullopt;
  }
  if (seconds > kMaxSeconds) return std::nullopt;  // int64 ns overflow
  const std::int64_t ns = seconds * 1'000'000'000 + fraction;
  return negative ? -ns : ns;
}

std::optional<std::int64_t> ParseNanoseconds(std::string_view text) {
  std::string_view s = Trim(text);
  bool negative = false;
  if (!s.empty() && (s.front() == '-' || s.front() == '+')) {
    negative = s.front() == '-';
    s.remove_prefix(1);
  }
  if (s.empty() || s.size() > 19) return std::nullopt;
  std::int64_t v = 0;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
    if (v > (std::numeric_limits<std::int64_t>::max() - (c - '0')) / 10) return std::nullopt;
    v = v * 10 + (c - '0');
  }
  return negative ? -v : v;
}

std::optional<std::int64_t> ParseTimestamp(std::string_view text, TimestampFormat format) {
  switch (format) {
    case TimestampFormat::kDateTime:
      return ParseDateTimeNs(text);
    case TimestampFormat::kSeconds:
      return ParseSecondsNs(text);
    case TimestampFormat::kNanoseconds:
      return ParseNanoseconds(text);
    case TimestampFormat::kAuto:
      break;
  }
  if (text.find(':') != std::string_view::npos) return ParseDateTimeNs(text);
  if (text.find_first_of(".eE") != std::string_view::npos) return ParseSecondsNs(text);
  return ParseNanoseconds(text);
}

std::vector<std::int64_t> ReadTimestampFile(const std::filesystem::path& path,
                                            TimestampFormat format) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open timestamp file");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  while (!lines.empty() && Trim(lines.back()).empty()) lines.pop_back();
  std::vector<std::int64_t> stamps;
  stamps.reserve(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto ns = ParseTimestamp(lines[i], format);
    if (!ns) {
      throw InputError(path.string(), fmt::format("line {}: not a timestamp: '{}'", i + 1,
                                                  Trim(lines[i]).substr(0, 60)));
    }
    stamps.push_back(*ns);
  }
  return stamps;
}

std::string FormatTimestamp(std::int64_t ns) {
  std::int64_t seconds = ns / 1'000'000'000;
  std::int64_t fraction = ns % 1'000'000'000;
  if (fraction < 0) fraction += 1'000'000'000, seconds -= 1;
  std::int64_t days = seconds / 86400;
  std::int64_t rest = seconds % 86400;
  if (rest < 0) rest += 86400, days -= 1;
  // civil_from_days (H. Hinnant).
  const std::int64_t z = days + 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  const unsigned d = doy - (153 * mp + 2) / 5 + 1;
  const unsigned m = mp < 10 ? mp + 3 : mp - 9;
  const std::int64_t y = static_cast<std::int64_t>(yoe) + era * 400 + (m <= 2);
  return fmt::format("{:04d}-{:02d}-{:02d} {:02d}:{:02d}:{:02d}.{:09d}", y, m, d, rest / 3600,
                     (rest / 60) % 60, rest % 60, fraction);
}

}  // namespace landmarker
