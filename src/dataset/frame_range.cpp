#include "landmarker/dataset/frame_range.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <charconv>
#include <vector>

namespace landmarker {
namespace {

bool ParseInt(const std::string& s, int& out) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

std::string FrameRange::ToString() const {
  if (first == 0 && last == std::numeric_limits<int>::max() && step == 1) return "all";
  std::string text = std::to_string(first) + ":";
  if (last != std::numeric_limits<int>::max()) text += std::to_string(last);
  if (step != 1) {
    text += ':';  // not ":" + ...: GCC 12 warns falsely (-Wrestrict) on that temporary
    text += std::to_string(step);
  }
  return text;
}

FrameRange ParseFrameRange(const std::string& text, const std::string& what) {
  FrameRange range;
  if (text.empty() || text == "all") return range;
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto colon = text.find(':', start);
    parts.push_back(
        text.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  const auto bad = [&](const std::string& why) {
    return UsageError(fmt::format(
        "{}: '{}' {} (expected A:B[:S], frames A to B inclusive, every S-th)", what, text, why));
  };
  if (parts.size() == 1) {
    // A single number selects that frame.
    if (!ParseInt(parts[0], range.first) || range.first < 0) throw bad("is not a frame number");
    range.last = range.first;
    return range;
  }
  if (parts.size() > 3) throw bad("has too many parts");
  if (!parts[0].empty() && (!ParseInt(parts[0], range.first) || range.first < 0)) {
    throw bad("has a bad first frame");
  }
  if (!parts[1].empty() && (!ParseInt(parts[1], range.last) || range.last < 0)) {
    throw bad("has a bad last frame");
  }
  if (parts.size() == 3 && !parts[2].empty() &&
      (!ParseInt(parts[2], range.step) || range.step < 1)) {
    throw bad("has a bad step (must be >= 1)");
  }
  if (range.last < range.first) throw bad("ends before it starts");
  return range;
}

}  // namespace landmarker
