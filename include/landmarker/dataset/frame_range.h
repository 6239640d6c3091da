#pragma once
// Frame selection "A:B[:S]": frame numbers A to B inclusive, every S-th. "A:" runs to the end,
// ":B" starts at 0, "" or ":" selects everything. Frame numbers are the drive's own (KITTI file
// numbers; position in the sorted file list for rigs).

#include <limits>
#include <string>

namespace landmarker {

struct FrameRange {
  int first = 0;
  int last = std::numeric_limits<int>::max();
  int step = 1;

  bool Contains(int index) const {
    return index >= first && index <= last && (index - first) % step == 0;
  }
  /// "0:4", "10:", "all".
  std::string ToString() const;
};

/// Parses "A:B[:S]"; throws UsageError naming `what` (e.g. "--frames") when malformed.
FrameRange ParseFrameRange(const std::string& text, const std::string& what = "frames");

}  // namespace landmarker
